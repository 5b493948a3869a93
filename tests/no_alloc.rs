//! The per-step path allocates nothing: fmi2DoStep + fmi2GetReal on a warmed-up instance, and
//! the model's own stepping, counted by a global allocator wrapper.

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use common::{vr, Fmu};
use escooter::fmi2::abi::fmi2GetReal;
use escooter::fmi2::ffi::fmi2OK;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|a| a.set(a.get() + 1));
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.with(|a| a.get())
}

#[test]
fn stepping_and_reading_outputs_does_not_allocate() {
    let f = Fmu::new("alloc");
    f.init(0.0, None);
    let outputs: Vec<u32> = [
        "feet.a_z",
        "feet.awz_rms",
        "comfort.index",
        "tire.rear_force",
    ]
    .iter()
    .map(|n| vr(n))
    .collect();
    let mut values = [0.0; 4];
    let h = 0.002;
    // Warm-up: lazily built matrices of every contact mode met on this road.
    let mut t = 0.0;
    for k in 0..5000 {
        assert_eq!(f.step(t, h), fmi2OK);
        t = (k + 1) as f64 * h;
    }
    let before = allocations();
    for k in 5000..10000 {
        assert_eq!(f.step(t, h), fmi2OK);
        let s = unsafe { fmi2GetReal(f.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()) };
        assert_eq!(s, fmi2OK);
        t = (k + 1) as f64 * h;
    }
    let during = allocations() - before;
    assert_eq!(during, 0, "{during} allocations in 5000 steps");
    assert!(values.iter().all(|v| v.is_finite()));
}
