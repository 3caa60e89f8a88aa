//! The right-hand side and the event functions allocate nothing: counted by
//! a global allocator, on the calling thread only.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::Path;

use offcrane::integrators::OdeSystem;
use offcrane::model::CraneModel;
use offcrane::scenario::load_scenario;

struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

fn note() {
    // try_with: the thread-locals may be gone while a thread shuts down.
    let _ = COUNTING.try_with(|on| {
        if on.get() {
            let _ = COUNT.try_with(|c| c.set(c.get() + 1));
        }
    });
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn allocations(f: impl FnOnce()) -> usize {
    COUNT.with(|c| c.set(0));
    COUNTING.with(|on| on.set(true));
    f();
    COUNTING.with(|on| on.set(false));
    COUNT.with(|c| c.get())
}

#[test]
fn rhs_and_events_do_not_allocate() {
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    for (file, sa) in
        [("lc2.toml", true), ("lc2.toml", false), ("lc3.toml", true), ("lc4.toml", true), ("lc2-flexible.toml", true)]
    {
        let mut sc = load_scenario(&examples.join(file)).unwrap().scenario;
        sc.case.shock_absorber = sa;
        let mut model = CraneModel::new(&sc).unwrap();
        let y = model.initial_state().unwrap().y;
        let mut dy = vec![0.0; y.len()];
        let mut g = vec![0.0; model.event_count()];
        model.rhs(0.0, &y, &mut dy);
        let n = allocations(|| {
            for i in 0..1000 {
                let t = 0.013 * i as f64;
                model.rhs(t, &y, &mut dy);
                model.events(t, &y, &mut g);
            }
        });
        assert_eq!(n, 0, "{file} (shock absorber {sa}): {n} allocations in 1000 evaluations");
        // The stiff integrator's W-solves, once the factor's storage exists.
        let mut b = dy.clone();
        assert_eq!(model.prepare_w(0.0, &y, 1e-3), Some(true));
        let n = allocations(|| {
            for i in 0..100 {
                assert_eq!(model.prepare_w(0.001 * i as f64, &y, 1e-3 * (1.0 + 0.01 * i as f64)), Some(true));
                model.solve_w(&mut b);
            }
        });
        assert_eq!(n, 0, "{file}: {n} allocations in 100 W-solves");
        assert!(dy.iter().all(|v| v.is_finite()));
    }
}

/// The load in the splash zone's waves (the benchmark case, the still
/// water raised so that the load starts wet): the water's fast sums and
/// their nodes, sized once, allocate nothing either.
#[test]
fn the_water_s_forces_do_not_allocate() {
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/cases/splash-lowering.toml");
    for raise in [0.0, 3.0] {
        let mut sc = load_scenario(&case).unwrap().scenario;
        sc.case.load.hydro.as_mut().unwrap().water_level += raise;
        let mut model = CraneModel::new(&sc).unwrap();
        let y = model.initial_state().unwrap().y;
        let mut dy = vec![0.0; y.len()];
        let mut g = vec![0.0; model.event_count()];
        model.rhs(0.0, &y, &mut dy);
        let n = allocations(|| {
            for i in 0..1000 {
                let t = 0.013 * i as f64;
                model.rhs(t, &y, &mut dy);
                model.events(t, &y, &mut g);
            }
        });
        assert_eq!(n, 0, "splash zone (water raised {raise} m): {n} allocations in 1000 evaluations");
        assert!(dy.iter().all(|v| v.is_finite()));
    }
}
