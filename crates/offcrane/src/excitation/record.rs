//! A recorded wave elevation as the sea state: a measured or generated time
//! series η(tₙ), n = 0 … N − 1, sampled every Δt at one point, turned into
//! wave components by its discrete Fourier transform.
//!
//! With the record's mean η̄ removed, Xₖ = Σₙ (ηₙ − η̄)·e^{−2πikn/N} and
//! X_{N−k} = conj Xₖ (a real record), so
//!
//! ηₙ − η̄ = Σ_{1 ≤ k < N/2} (2|Xₖ|/N)·cos(ωₖ·n·Δt + arg Xₖ) (+ the Nyquist term
//! X_{N/2}·(−1)ⁿ/N for even N),  ωₖ = 2πk/(N·Δt):
//!
//! components of amplitude aₖ = 2|Xₖ|/N and phase arg Xₖ at the record's
//! first sample. A run's t = 0 is the record's time `start` after its first
//! sample, so a component's phase at the run's start is arg Xₖ + ωₖ·start.
//! The sum reproduces every sample exactly (to round-off) when all
//! components are kept; the run keeps those inside its frequency range (the
//! RAO tables' range), and the Nyquist term is always left out (a record
//! should be sampled far faster than its waves). Between samples the sum is
//! the record's trigonometric interpolation, and beyond the record's length
//! N·Δt it repeats: a run should not outlast the record (the scenario warns).
//!
//! The transform is rustfft's, for any N (mixed radix, Bluestein for
//! large prime factors), O(N log N).

use crate::message::number;
use std::f64::consts::TAU;

use rustfft::{num_complex::Complex, FftPlanner};

use super::Wave;

/// Fewest samples a record must have.
pub const MIN_RECORD_SAMPLES: usize = 16;

/// Largest deviation of a sample's time from the uniform grid t₀ + n·Δt, as
/// a fraction of Δt (times written with a few decimals stay well inside).
const GRID_TOLERANCE: f64 = 0.01;

/// Most bands of the averaged periodogram ([`ElevationRecord::periodogram`]).
pub const PERIODOGRAM_BANDS: usize = 100;

/// A wave elevation record sampled uniformly in time.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ElevationRecord {
    /// Time of the first sample in the file's clock, s.
    pub t0: f64,
    /// Sampling interval Δt, s.
    pub dt: f64,
    /// The elevations ηₙ, m, the n-th at t₀ + n·Δt (shared, not copied,
    /// by a clone: every case of a parameter grid holds its record).
    pub elevation: std::sync::Arc<[f64]>,
}

/// What is wrong with a record file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecordError {
    /// A line is malformed.
    #[error("line {line}: {message}")]
    Syntax {
        /// Line number, from 1.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// The record as a whole cannot be used.
    #[error("{0}")]
    Record(String),
}

/// Reads a record from CSV text: a header line naming the columns, then one
/// row per sample. The columns `t_s` (time, s) and `wave_elevation_m`
/// (elevation, m) are used and any others ignored, so the `motion.csv` that
/// `offcrane sea` writes is itself a record. Blank lines and lines starting
/// with `#` are skipped. The times must increase uniformly (each within 1 %
/// of Δt of the grid t₀ + n·Δt); at least [`MIN_RECORD_SAMPLES`] rows. A
/// leading UTF-8 byte-order mark is ignored.
pub fn read_record_csv(text: &str) -> Result<ElevationRecord, RecordError> {
    let text = text.strip_prefix(super::rao::BOM).unwrap_or(text);
    let mut lines =
        text.lines().enumerate().map(|(i, l)| (i + 1, l.trim())).filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (header_line, header) = lines.next().ok_or(RecordError::Record("the file has no header line".into()))?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let column = |name: &str| -> Result<usize, RecordError> {
        let mut found = names.iter().enumerate().filter(|(_, n)| **n == name).map(|(c, _)| c);
        match (found.next(), found.next()) {
            (Some(c), None) => Ok(c),
            (Some(_), Some(_)) => {
                Err(RecordError::Syntax { line: header_line, message: format!("two columns are named `{name}`") })
            }
            (None, _) => Err(RecordError::Syntax {
                line: header_line,
                message: format!("no column `{name}` (a record needs the columns t_s and wave_elevation_m)"),
            }),
        }
    };
    let (ct, ce) = (column("t_s")?, column("wave_elevation_m")?);
    let mut times = Vec::new();
    let mut elevation = Vec::new();
    let mut rows = Vec::new();
    for (line, l) in lines {
        let cells: Vec<&str> = l.split(',').map(str::trim).collect();
        if cells.len() != names.len() {
            return Err(RecordError::Syntax {
                line,
                message: format!("{} values, but the header names {} columns", cells.len(), names.len()),
            });
        }
        let value = |c: usize| -> Result<f64, RecordError> {
            let v: f64 = cells[c].parse().map_err(|_| RecordError::Syntax {
                line,
                message: format!("{} in column {} is not a number", crate::message::quote(cells[c]), names[c]),
            })?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(RecordError::Syntax { line, message: format!("{} must be finite, got {v}", names[c]) })
            }
        };
        times.push(value(ct)?);
        elevation.push(value(ce)?);
        rows.push(line);
    }
    let n = times.len();
    if n < MIN_RECORD_SAMPLES {
        return Err(RecordError::Record(format!(
            "the record has {n} samples; at least {MIN_RECORD_SAMPLES} are needed"
        )));
    }
    let t0 = times[0];
    let dt = (times[n - 1] - t0) / (n - 1) as f64;
    if dt <= 0.0 {
        return Err(RecordError::Syntax { line: rows[n - 1], message: "the times t_s must increase".into() });
    }
    for (k, (&t, &line)) in times.iter().zip(&rows).enumerate() {
        let grid = t0 + k as f64 * dt;
        if (t - grid).abs() > GRID_TOLERANCE * dt {
            return Err(RecordError::Syntax {
                line,
                message: format!(
                    "t_s = {} s is off the record's uniform grid t₀ + n·Δt = {} s (Δt = {} s from the first \
                     and last times); a record must be sampled at a constant interval",
                    number(t),
                    number(grid),
                    number(dt)
                ),
            });
        }
    }
    Ok(ElevationRecord { t0, dt, elevation: elevation.into() })
}

impl ElevationRecord {
    /// Number of samples N.
    pub fn len(&self) -> usize {
        self.elevation.len()
    }

    /// Whether the record has no samples.
    pub fn is_empty(&self) -> bool {
        self.elevation.is_empty()
    }

    /// The record's length N·Δt, s: the period with which its components
    /// repeat.
    pub fn duration(&self) -> f64 {
        self.len() as f64 * self.dt
    }

    /// The mean elevation η̄, m.
    pub fn mean(&self) -> f64 {
        self.elevation.iter().sum::<f64>() / self.len() as f64
    }

    /// The variance of the elevation about its mean, m².
    pub fn variance(&self) -> f64 {
        let m = self.mean();
        self.elevation.iter().map(|e| (e - m) * (e - m)).sum::<f64>() / self.len() as f64
    }

    /// The significant height Hm0 = 4·√(variance), m.
    pub fn significant_height(&self) -> f64 {
        4.0 * self.variance().sqrt()
    }

    /// The frequency spacing Δω = 2π/(N·Δt) of the components, rad/s.
    pub fn frequency_spacing(&self) -> f64 {
        TAU / self.duration()
    }

    /// The Nyquist frequency π/Δt, rad/s.
    pub fn nyquist(&self) -> f64 {
        std::f64::consts::PI / self.dt
    }

    /// All the record's components (1 ≤ k < N/2), in ascending frequency,
    /// phases at the record time `start` s after its first sample (the run's
    /// t = 0): η(t) − η̄ = Σ aₖ cos(ωₖ t + φₖ) at the recorded point.
    pub fn components(&self, start: f64) -> Vec<Wave> {
        let n = self.len();
        let mean = self.mean();
        let mut buf: Vec<Complex<f64>> = self.elevation.iter().map(|&e| Complex::new(e - mean, 0.0)).collect();
        FftPlanner::new().plan_fft_forward(n).process(&mut buf);
        let dw = self.frequency_spacing();
        (1..n.div_ceil(2))
            .map(|k| {
                let x = buf[k];
                let omega = k as f64 * dw;
                Wave { amplitude: 2.0 * x.norm() / n as f64, omega, phase: (x.arg() + omega * start).rem_euclid(TAU) }
            })
            .collect()
    }

    /// The band-averaged periodogram: (ω rad/s, S(ω) m²·s/rad) of the
    /// components between `lo` and `hi` rad/s, Sₖ = aₖ²/(2Δω) averaged over
    /// bands of equally many neighbouring components (at most
    /// [`PERIODOGRAM_BANDS`] bands), each at its mean frequency. Its integral
    /// over the range is the components' variance there.
    pub fn periodogram(&self, lo: f64, hi: f64) -> Vec<(f64, f64)> {
        let dw = self.frequency_spacing();
        self.bands(lo, hi)
            .iter()
            .map(|band| {
                let n = band.len() as f64;
                let omega = band.iter().map(|w| w.omega).sum::<f64>() / n;
                let density = band.iter().map(|w| w.amplitude * w.amplitude / (2.0 * dw)).sum::<f64>() / n;
                (omega, density)
            })
            .collect()
    }

    /// The components between `lo` and `hi` rad/s in the periodogram's
    /// bands.
    fn bands(&self, lo: f64, hi: f64) -> Vec<Vec<Wave>> {
        let inside: Vec<Wave> = self.components(0.0).into_iter().filter(|w| w.omega >= lo && w.omega <= hi).collect();
        let m = inside.len().div_ceil(PERIODOGRAM_BANDS).max(1);
        inside.chunks(m).map(<[Wave]>::to_vec).collect()
    }

    /// The peak period, s: 2π over the frequency of the largest component
    /// in the highest band of the periodogram over all frequencies (an
    /// estimate: a measured sea has no exact Tp; the band keeps one stray
    /// component from setting it).
    pub fn peak_period(&self) -> f64 {
        let energy = |b: &Vec<Wave>| b.iter().map(|w| w.amplitude * w.amplitude).sum::<f64>() / b.len() as f64;
        let bands = self.bands(0.0, f64::INFINITY);
        let peak = bands.iter().fold(None, |best: Option<&Vec<Wave>>, b| match best {
            Some(x) if energy(x) >= energy(b) => Some(x),
            _ => Some(b),
        });
        let largest = peak
            .and_then(|b| b.iter().copied().reduce(|x, y| if y.amplitude > x.amplitude { y } else { x }))
            .map_or(f64::NAN, |w| w.omega);
        TAU / largest
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A record of pseudo-random elevations (a fixed linear congruential
    /// sequence), `n` samples every 0.3 s.
    fn noise(n: usize) -> ElevationRecord {
        let mut x: u64 = 12345;
        let elevation: Vec<f64> = (0..n)
            .map(|_| {
                x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                (x >> 11) as f64 / (1u64 << 53) as f64 - 0.3
            })
            .collect();
        ElevationRecord { t0: 0.0, dt: 0.3, elevation: elevation.into() }
    }

    #[test]
    fn the_components_sum_to_the_samples() {
        // Odd N has no Nyquist term, so the sum is the record less its mean;
        // for even N the left-out Nyquist term is X_{N/2}(−1)ⁿ/N.
        for n in [257usize, 300] {
            let r = noise(n);
            let waves = r.components(0.0);
            assert_eq!(waves.len(), n.div_ceil(2) - 1);
            let mean = r.mean();
            let nyquist = if n % 2 == 0 {
                r.elevation
                    .iter()
                    .enumerate()
                    .map(|(i, e)| (e - mean) * if i % 2 == 0 { 1.0 } else { -1.0 })
                    .sum::<f64>()
                    / n as f64
            } else {
                0.0
            };
            for (i, e) in r.elevation.iter().enumerate() {
                let t = i as f64 * r.dt;
                let sum: f64 = waves.iter().map(|w| w.amplitude * (w.omega * t + w.phase).cos()).sum();
                let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
                assert!((sum + nyquist * sign - (e - mean)).abs() < 1e-12, "N {n} sample {i}: {sum} vs {}", e - mean);
            }
            // Parseval: the components' variance is the record's less the
            // Nyquist term's.
            let var: f64 = waves.iter().map(|w| w.amplitude * w.amplitude / 2.0).sum();
            assert!((var + nyquist * nyquist - r.variance()).abs() < 1e-12 * r.variance());
            // A later start shifts every phase by ω·start.
            let later = r.components(0.9);
            let t = 2.1;
            let a: f64 = waves.iter().map(|w| w.amplitude * (w.omega * (t + 0.9) + w.phase).cos()).sum();
            let b: f64 = later.iter().map(|w| w.amplitude * (w.omega * t + w.phase).cos()).sum();
            assert!((a - b).abs() < 1e-12);
        }
    }

    #[test]
    fn the_periodogram_integrates_to_the_variance() {
        // 500 components: 100 bands of five each, ∫S dω = Σ S·5Δω.
        let r = noise(1002);
        let bands = r.periodogram(0.0, f64::INFINITY);
        assert_eq!(bands.len(), PERIODOGRAM_BANDS);
        let m = (r.len().div_ceil(2) - 1).div_ceil(PERIODOGRAM_BANDS);
        let integral: f64 = bands.iter().map(|(_, s)| s * m as f64 * r.frequency_spacing()).sum();
        let var: f64 = r.components(0.0).iter().map(|w| w.amplitude * w.amplitude / 2.0).sum();
        assert!((integral / var - 1.0).abs() < 1e-12, "{integral} vs {var}");
    }

    #[test]
    fn a_csv_record_reads_or_says_why_not() {
        let mut text = String::from("# a comment\nwave_elevation_m, t_s\n");
        for n in 0..20 {
            text += &format!("{},{:.3}\n", 0.1 * n as f64, 5.0 + 0.1 * n as f64);
        }
        let r = read_record_csv(&text).unwrap();
        assert_eq!(r.len(), 20);
        assert!((r.dt - 0.1).abs() < 1e-12 && r.t0 == 5.0);
        assert!((r.elevation[3] - 0.3).abs() < 1e-12);
        let err = |t: &str| read_record_csv(t).unwrap_err().to_string();
        assert_eq!(err(""), "the file has no header line");
        assert!(err("t_s,t_s,wave_elevation_m\n").contains("two columns are named `t_s`"));
        assert!(err("t_s,wave_elevation_m\n0,1,2\n").starts_with("line 2: 3 values"));
        assert!(err("t_s,wave_elevation_m\n0,x\n").contains("`x` in column wave_elevation_m is not a number"));
        // A byte-order mark before the header is ignored.
        assert_eq!(read_record_csv(&format!("\u{feff}{}", &text["# a comment\n".len()..])).unwrap(), r);
        // A long cell with a backquote: one clean line, the value cut.
        let v = format!("0`{}", "7".repeat(200));
        let m = crate::message::one_line(&err(&format!("t_s,wave_elevation_m\n0,{v}\n")));
        assert_eq!(
            m,
            format!(
                "line 2: \"0`{}…\" (162 more characters) in column wave_elevation_m is not a number",
                "7".repeat(38)
            )
        );
        let backwards: String = std::iter::once("t_s,wave_elevation_m\n".to_string())
            .chain((0..16).map(|n| format!("{},0\n", -n)))
            .collect();
        assert!(err(&backwards).contains("must increase"), "{}", err(&backwards));
    }
}
