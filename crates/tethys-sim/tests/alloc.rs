//! No allocation per step: the closed loop of the reference workload (docs/performance.md) runs
//! without touching the heap.
//!
//! A counting global allocator counts, per thread, the allocations made while the thread's flag
//! is set; the flag is set only around `ClosedLoop::run`, after the loop was built. Counts are
//! per thread because the test harness runs the tests of this binary in parallel. The property
//! is a count (zero), not a timing.

// A `GlobalAlloc` implementation is `unsafe` by definition (the trait is an `unsafe trait` and
// its methods are `unsafe fn`). This file only forwards to the system allocator and counts, and
// it is a test binary of its own, so the workspace's `unsafe_code = "deny"` is lifted here only.
#![allow(unsafe_code)]

#[path = "../benches/common/mod.rs"]
mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use tethys_sim::{Discard, Recorder, Sample};

/// Forwards to [`System`], counting the allocations (and reallocations) of a thread that has
/// [`COUNTING`] set.
struct CountingAllocator;

thread_local! {
    /// Whether this thread's allocations are counted. `const` initialisers of types without a
    /// destructor: using these never allocates.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    /// This thread's counted allocations.
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

fn count() {
    if COUNTING.try_with(Cell::get).unwrap_or(false) {
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
    }
}

// SAFETY: every method forwards to `System` with the caller's arguments unchanged; counting has
// no effect on the memory returned.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: forwarded as is; the caller upholds `GlobalAlloc::alloc`'s contract.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: as for `alloc`.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: `ptr` and `layout` come from this allocator, i.e. from `System`.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` and `layout` come from this allocator, i.e. from `System`.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// The allocations made by this thread while running `f`.
fn allocations_during<T>(f: impl FnOnce() -> T) -> (u64, T) {
    let before = ALLOCATIONS.with(Cell::get);
    COUNTING.with(|c| c.set(true));
    let out = f();
    COUNTING.with(|c| c.set(false));
    (ALLOCATIONS.with(Cell::get) - before, out)
}

/// 10,000 controller samples (100,000 RK4 steps) of the reference workload.
fn config() -> tethys_sim::SimConfig {
    common::config_for(10.0)
}

/// Runs the built loop `sim` for 10,000 samples into `recorder`, counting allocations only
/// inside `ClosedLoop::run`.
fn count_run<C, R>(sim: &mut common::Workload<C>, recorder: &mut R) -> u64
where
    C: tethys_controllers::Controller<2>,
    R: Recorder<2>,
{
    let config = config();
    let x0 = common::x0();
    let reference = tethys_sim::PaperTrajectory;
    let (n, outcome) = allocations_during(|| sim.run(&reference, x0, &config, recorder));
    let outcome = outcome.expect("the workload runs");
    assert!(outcome.is_completed(), "{:?}", outcome.stop);
    assert_eq!(outcome.samples, 10_000);
    n
}

#[test]
fn the_reference_workload_runs_without_allocating() {
    let arm = common::arm();
    let counts = [
        (
            "smc",
            count_run(&mut common::closed_loop(arm, common::smc()), &mut Discard),
        ),
        (
            "nsm",
            count_run(&mut common::closed_loop(arm, common::nsm()), &mut Discard),
        ),
        (
            "nftsm",
            count_run(&mut common::closed_loop(arm, common::nftsm()), &mut Discard),
        ),
        (
            "cnft-asta",
            count_run(
                &mut common::closed_loop(arm, common::cnft_asta()),
                &mut Discard,
            ),
        ),
    ];
    for (name, n) in counts {
        assert_eq!(n, 0, "{name}: {n} allocations during run");
    }
}

/// The counter sees allocations made inside `run`: a growing `Vec` recorder reallocates.
/// (Without this, a broken counter would pass the test above.)
#[test]
fn the_counter_sees_allocations_inside_run() {
    let mut trace: Vec<Sample<2>> = Vec::new();
    let n = count_run(
        &mut common::closed_loop(common::arm(), common::cnft_asta()),
        &mut trace,
    );
    assert_eq!(trace.len(), 10_000);
    // Amortised doubling from empty: about log2(10,000) ≈ 14 (re)allocations.
    assert!(n >= 10, "only {n} allocations counted for a growing Vec");
}
