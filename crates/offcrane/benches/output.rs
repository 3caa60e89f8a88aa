//! Writing the time series: the CSV of a rigid LC-2 run (6 001 rows of
//! `results::COLUMN_COUNT` columns) with the shortest round-trip digits
//! laid out as `{}` does, by `std::fmt` (as before issue 8) and by the
//! table's writer (`results::CsvWriter`: zmij's digits laid out in a
//! fixed cell, each row read from the sample's fields), whole and one row
//! at a time.

use std::hint::black_box;
use std::io::Write;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use offcrane::results::{self, CsvWriter, Sample};
use offcrane::scenario::load_scenario;
use offcrane::simulate;

fn lc2_samples() -> Vec<Sample> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc2.toml");
    let sc = load_scenario(&path).unwrap().scenario;
    simulate::run(&sc, &mut |_| {}).unwrap().samples
}

/// The CSV as it was written before issue 8: `write!("{v}")` for every value.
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
    let mut reference = Vec::new();
    csv_by_display(&mut reference, &samples);
    let mut fast = Vec::new();
    results::csv_to(&mut fast, &samples).unwrap();
    assert_eq!(reference, fast, "the same bytes");

    let mut g = c.benchmark_group("csv_lc2");
    g.sample_size(20);
    g.bench_function("std_fmt", |b| {
        b.iter(|| {
            let mut out = Vec::with_capacity(reference.len());
            csv_by_display(&mut out, black_box(&samples));
            out
        })
    });
    // The table's writer (`results::csv_to`); the name is kept from issue 8.
    g.bench_function("zmij_table", |b| {
        b.iter(|| {
            let mut out = Vec::with_capacity(reference.len());
            results::csv_to(&mut out, black_box(&samples)).unwrap();
            out
        })
    });
    g.finish();

    // One row of 29 values, into a writer that discards it: the writer's
    // cost per row, without the growth of an output buffer.
    let mut g = c.benchmark_group("csv_row");
    g.throughput(Throughput::Elements(1));
    let mut i = 0;
    let mut next = || {
        i = (i + 1) % samples.len();
        &samples[i]
    };
    let mut w = CsvWriter::new(std::io::sink()).unwrap();
    g.bench_function("table", |b| b.iter(|| w.row(black_box(next())).unwrap()));
    g.finish();
}

criterion_group!(benches, csv);
criterion_main!(benches);
