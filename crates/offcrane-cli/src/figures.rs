//! The figures of a run: rope tensions and load height against time.

use offcrane::simulate::RunOutput;
use offcrane_plot::{Figure, Panel, Series};

fn series(label: &str, out: &RunOutput, f: impl Fn(&offcrane::results::Sample) -> f64) -> Series {
    Series {
        label: label.to_string(),
        x: out.samples.iter().map(|s| s.t).collect(),
        y: out.samples.iter().map(f).collect(),
    }
}

/// A case or crane name for the terminal or a figure title: on one line,
/// cut after 80 characters.
pub fn short_name(name: &str) -> String {
    offcrane::message::one_line(&offcrane::message::cut(name, 80, 60))
}

/// Three panels as in the paper's Figs. 8 and 9: (a) hoist rope tension,
/// (b) luffing rope tension, (c) load z, one series per variant.
pub fn run_figure(title: &str, variants: &[(String, &RunOutput)]) -> Figure {
    let panel = |name: &str, y_label: &str, f: &dyn Fn(&offcrane::results::Sample) -> f64| Panel {
        title: name.to_string(),
        x_label: "t [s]".to_string(),
        y_label: y_label.to_string(),
        series: variants.iter().map(|(l, o)| series(l, o, f)).collect(),
        include: vec![],
    };
    let mut fig = Figure::new(short_name(title));
    fig.panels = vec![
        panel("(a) hoist rope force, one line", "tension [kN]", &|s| s.hoist_tension / 1e3),
        panel("(b) luffing rope force, one line", "tension [kN]", &|s| s.luffing_tension / 1e3),
        panel("(c) z coordinate of the load", "z [m]", &|s| s.load[2]),
    ];
    fig.height = Figure::default_height(fig.rows());
    fig
}
