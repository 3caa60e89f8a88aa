//! Writing the time series: the CSV of a rigid LC-2 run (6 001 rows of
//! `results::COLUMN_COUNT` columns) with the shortest round-trip digits
//! laid out as `{}` does, by `std::fmt` (as before issue 8) and by the
//! table's writer (zmij digits).

use std::hint::black_box;
use std::io::Write;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use offcrane::results::{self, Sample};
use offcrane::scenario::load_scenario;
use offcrane::simulate;

fn lc2_samples() -> Vec<Sample> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc2.toml");
    let sc = load_scenario(&path).unwrap().scenario;
    simulate::run(&sc, &mut |_| {}).unwrap().samples
}

/// The CSV as it was written before: `write!("{v}")` for every value.
fn csv_by_display(out: &mut Vec<u8>, samples: &[Sample]) {
    writeln!(out, "{}", results::csv_header()).unwrap();
    for s in samples {
        for (i, v) in s.values().iter().enumerate() {
            if i > 0 {
                out.push(b',');
            }
            write!(out, "{v}").unwrap();
        }
        out.push(b'\n');
    }
}

fn csv(c: &mut Criterion) {
    let samples = lc2_samples();
    let mut g = c.benchmark_group("csv_lc2");
    g.sample_size(20);
    let mut reference = Vec::new();
    csv_by_display(&mut reference, &samples);
    let mut fast = Vec::new();
    results::csv_to(&mut fast, &samples).unwrap();
    assert_eq!(reference, fast, "the same bytes");
    g.bench_function("std_fmt", |b| {
        b.iter(|| {
            let mut out = Vec::with_capacity(reference.len());
            csv_by_display(&mut out, black_box(&samples));
            out
        })
    });
    g.bench_function("zmij_table", |b| {
        b.iter(|| {
            let mut out = Vec::with_capacity(reference.len());
            results::csv_to(&mut out, black_box(&samples)).unwrap();
            out
        })
    });
    g.finish();
}

criterion_group!(benches, csv);
criterion_main!(benches);
