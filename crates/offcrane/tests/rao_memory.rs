//! A small RAO file makes a small table or a refusal, never a large
//! allocation: the readers check the grid's completeness from the distinct
//! frequencies and headings before they allocate it (issue 20, item 8).
//! The memory is measured by a global allocator, on the calling thread
//! only: the peak of the bytes it holds, and any single allocation over
//! [`CAP`] refused (the process aborts) rather than made.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::fmt::Write as _;

use offcrane::excitation::{read_csv, read_wamit4, HeadingConvention, PhaseConvention};

struct Peak;

/// Largest single allocation allowed while measuring, bytes.
const CAP: usize = 64 << 20;

thread_local! {
    static MEASURING: Cell<bool> = const { Cell::new(false) };
    static LIVE: Cell<isize> = const { Cell::new(0) };
    static PEAK: Cell<isize> = const { Cell::new(0) };
}

/// Counts `delta` bytes on this thread while measuring; false if a single
/// allocation of `size` bytes is over the cap.
fn note(delta: isize, size: usize) -> bool {
    // try_with: the thread-locals may be gone while a thread shuts down.
    MEASURING
        .try_with(|on| {
            if !on.get() {
                return true;
            }
            if size > CAP {
                return false;
            }
            let _ = LIVE.try_with(|l| {
                l.set(l.get() + delta);
                let _ = PEAK.try_with(|p| p.set(p.get().max(l.get())));
            });
            true
        })
        .unwrap_or(true)
}

unsafe impl GlobalAlloc for Peak {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if !note(layout.size() as isize, layout.size()) {
            return std::ptr::null_mut();
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        note(-(layout.size() as isize), 0);
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if !note(new_size as isize - layout.size() as isize, new_size) {
            return std::ptr::null_mut();
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Peak = Peak;

/// `f`'s result and the peak of the bytes it held at once, on this thread.
fn peak_bytes<T>(f: impl FnOnce() -> T) -> (T, usize) {
    LIVE.with(|l| l.set(0));
    PEAK.with(|p| p.set(0));
    MEASURING.with(|on| on.set(true));
    let r = f();
    MEASURING.with(|on| on.set(false));
    (r, PEAK.with(|p| p.get()).max(0) as usize)
}

/// Rows of 20 000 distinct periods, each at its own heading.
const ROWS: usize = 20_000;

#[test]
fn a_csv_of_rows_each_with_its_own_period_and_heading_is_refused_in_small_memory() {
    let mut text = String::from("period_s,heading_deg,heave_amp_m_m,heave_phase_deg\n");
    for i in 0..ROWS {
        let _ = writeln!(text, "{},{},1,0", 2.0 + 0.001 * i as f64, 0.01 * i as f64);
    }
    let (r, peak) = peak_bytes(|| read_csv(&text, PhaseConvention::Lead, HeadingConvention::GoingTo));
    let e = r.unwrap_err().to_string();
    // The first period (2 s, read at 0°) lacks the second heading read.
    assert_eq!(e, "the table has no row for period 2.0000 s at heading 0.01° (every period needs every heading)",);
    // The grid would be 4·10⁸ cells of 96 bytes; the rows are 20 000 of
    // 136 bytes, with their indices: 20 times the file's 390 kB is ample.
    assert!(peak < 20 * text.len(), "peak {peak} bytes for a file of {} bytes", text.len());
}

#[test]
fn a_wamit_file_of_lines_each_with_its_own_period_and_heading_is_refused_in_small_memory() {
    let mut text = String::new();
    for i in 0..ROWS {
        let _ = writeln!(text, "  {}  {}  3  1.0  0.0  1.0  0.0", 2.0 + 0.001 * i as f64, 0.01 * i as f64);
    }
    let (r, peak) = peak_bytes(|| read_wamit4(&text, 1.0));
    let e = r.unwrap_err().to_string();
    assert_eq!(e, "the table has no row for period 2.0000 s at heading 0.01° (every period needs every heading)",);
    assert!(peak < 20 * text.len(), "peak {peak} bytes for a file of {} bytes", text.len());
}

#[test]
fn a_complete_grid_is_read_in_memory_in_proportion_to_it() {
    // 150 periods × 120 headings, every mode: 108 000 lines of .4.
    let mut text = String::new();
    for p in 0..150 {
        for h in 0..120 {
            for mode in 1..=6 {
                let _ = writeln!(text, "{} {} {mode} 1 0 0.5 0.25", 3.0 + 0.1 * p as f64, 3.0 * h as f64);
            }
        }
    }
    let (r, peak) = peak_bytes(|| read_wamit4(&text, 10.0));
    let t = r.unwrap();
    assert_eq!((t.omegas().len(), t.headings().len()), (150, 120));
    // Per cell of the grid, the reader holds its row as read (136 bytes,
    // up to twice while the list grows), its index entry (about 32), the
    // table's six RAOs (96) and their shared copy (96): at most about 500
    // bytes, against the file's six lines of about 26 bytes (157): within
    // 4 times the file, where an N × N grid would be 18 000 times it.
    assert!(peak < 4 * text.len(), "peak {peak} bytes for a file of {} bytes", text.len());
}
