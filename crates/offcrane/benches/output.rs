//! Writing the time series: the CSV of a rigid LC-2 run (6 001 rows of
//! `results::COLUMN_COUNT` columns) with the shortest round-trip digits
//! laid out as `{}` does, by `std::fmt` (as before issue 8), by the
//! writer as it was from issue 8 to issue 24 (zmij's text, then its layout
//! redone, each value through the column table's function pointer) and by
//! the table's writer (`results::CsvWriter`: zmij's digits laid out in
//! place since issue 24, point 3), whole and one row at a time.

use std::hint::black_box;
use std::io::Write;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use offcrane::results::{self, CsvWriter, Sample, COLUMNS};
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

/// `results::push_decimal` as it was from issue 8 to issue 24, point 3:
/// zmij's text, searched for an exponent, its ".0" dropped or its
/// exponent written out.
fn push_decimal_before(out: &mut Vec<u8>, v: f64, buffer: &mut zmij::Buffer) {
    if !v.is_finite() {
        out.extend_from_slice(if v.is_nan() {
            b"NaN"
        } else if v > 0.0 {
            b"inf"
        } else {
            b"-inf"
        });
        return;
    }
    let text = buffer.format_finite(v).as_bytes();
    if !text.contains(&b'e') {
        out.extend_from_slice(text.strip_suffix(b".0").unwrap_or(text));
        return;
    }
    let (negative, text) = match text.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, text),
    };
    let (mantissa, exponent) = match text.iter().position(|&c| c == b'e' || c == b'E') {
        Some(i) => {
            let (m, e) = (&text[..i], &text[i + 1..]);
            let (sign, digits) = match e.split_first() {
                Some((b'-', d)) => (-1i32, d),
                Some((b'+', d)) => (1, d),
                _ => (1, e),
            };
            (m, sign * digits.iter().fold(0i32, |acc, &d| acc * 10 + i32::from(d - b'0')))
        }
        None => (text, 0),
    };
    let dot = mantissa.iter().position(|&c| c == b'.').unwrap_or(mantissa.len());
    let mut digits = [0u8; 40];
    let mut len = 0;
    for &c in mantissa.iter().filter(|&&c| c != b'.') {
        digits[len] = c;
        len += 1;
    }
    let mut point = dot as i32 + exponent;
    let leading = digits[..len].iter().take_while(|&&c| c == b'0').count();
    let digits_all = digits;
    let mut d = &digits_all[leading..len];
    point -= leading as i32;
    while let Some((&b'0', rest)) = d.split_last() {
        d = rest;
    }
    if negative {
        out.push(b'-');
    }
    if d.is_empty() {
        out.push(b'0');
    } else if point <= 0 {
        out.extend_from_slice(b"0.");
        out.extend(std::iter::repeat_n(b'0', (-point) as usize));
        out.extend_from_slice(d);
    } else if point as usize >= d.len() {
        out.extend_from_slice(d);
        out.extend(std::iter::repeat_n(b'0', point as usize - d.len()));
    } else {
        let (int, frac) = d.split_at(point as usize);
        out.extend_from_slice(int);
        out.push(b'.');
        out.extend_from_slice(frac);
    }
}

/// The writer as it was from issue 8 to issue 24, point 3: a line of
/// `push_decimal_before` of each column's value, through its function
/// pointer, then into a 64 KiB `BufWriter`.
struct WriterBefore<W: Write> {
    out: std::io::BufWriter<W>,
    line: Vec<u8>,
    buffer: zmij::Buffer,
}

impl<W: Write> WriterBefore<W> {
    fn new(out: W) -> Self {
        let mut out = std::io::BufWriter::with_capacity(1 << 16, out);
        out.write_all(results::csv_header().as_bytes()).unwrap();
        out.write_all(b"\n").unwrap();
        WriterBefore { out, line: Vec::with_capacity(64 * COLUMNS.len()), buffer: zmij::Buffer::new() }
    }

    fn row(&mut self, s: &Sample) {
        self.line.clear();
        for (i, c) in COLUMNS.iter().enumerate() {
            if i > 0 {
                self.line.push(b',');
            }
            push_decimal_before(&mut self.line, (c.value)(s), &mut self.buffer);
        }
        self.line.push(b'\n');
        self.out.write_all(&self.line).unwrap();
    }
}

fn csv(c: &mut Criterion) {
    let samples = lc2_samples();
    let mut reference = Vec::new();
    csv_by_display(&mut reference, &samples);
    let mut fast = Vec::new();
    results::csv_to(&mut fast, &samples).unwrap();
    assert_eq!(reference, fast, "the same bytes");
    let mut before = WriterBefore::new(Vec::new());
    for s in &samples {
        before.row(s);
    }
    assert_eq!(before.out.into_inner().unwrap(), fast, "the same bytes as before");

    let mut g = c.benchmark_group("csv_lc2");
    g.sample_size(20);
    g.bench_function("std_fmt", |b| {
        b.iter(|| {
            let mut out = Vec::with_capacity(reference.len());
            csv_by_display(&mut out, black_box(&samples));
            out
        })
    });
    g.bench_function("zmij_text_layout", |b| {
        b.iter(|| {
            let mut w = WriterBefore::new(Vec::with_capacity(reference.len()));
            for s in black_box(&samples) {
                w.row(s);
            }
            w.out.into_inner().unwrap()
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
    let mut w = WriterBefore::new(std::io::sink());
    g.bench_function("zmij_text_layout", |b| b.iter(|| w.row(black_box(next()))));
    let mut w = CsvWriter::new(std::io::sink()).unwrap();
    g.bench_function("table", |b| b.iter(|| w.row(black_box(next())).unwrap()));
    g.finish();
}

criterion_group!(benches, csv);
criterion_main!(benches);
