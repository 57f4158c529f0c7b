//! fmi2DoStep allocates nothing on the heap after the first step, for every catalog FMU and
//! both solvers. The FMI functions are called in-process (the rlib) so that this binary's
//! counting global allocator sees the FMU's allocations.

use robofmu::fmi2::export::*;
use robofmu::fmi2::types::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::CString;
use std::ptr;

struct Counting;

thread_local! {
    /// Allocations made by this thread while counting was on.
    static COUNT: Cell<u64> = const { Cell::new(0) };
    static ON: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        if ON.with(|o| o.get()) {
            COUNT.with(|c| c.set(c.get() + 1));
        }
        System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        System.dealloc(p, l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        if ON.with(|o| o.get()) {
            COUNT.with(|c| c.set(c.get() + 1));
        }
        System.realloc(p, l, n)
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

/// Heap allocations made by `f` on this thread.
fn allocations(f: impl FnOnce()) -> u64 {
    COUNT.with(|c| c.set(0));
    ON.with(|o| o.set(true));
    f();
    ON.with(|o| o.set(false));
    COUNT.with(|c| c.get())
}

#[test]
fn do_step_allocates_nothing_after_the_first_step() {
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    // The counter sees allocations, or a zero below would prove nothing.
    assert_eq!(allocations(|| drop(std::hint::black_box(vec![0u8; 16]))), 1);
    for e in robofmu::catalog() {
        let iface = e.interface;
        let id = &iface.model_identifier;
        let start = iface.start_values().inputs;
        let inputs: Vec<u32> = iface
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == robofmu::cosim::interface::Causality::Input)
            .map(|(i, _)| i as u32)
            .collect();
        let method = iface.value_reference("solver.method").unwrap();
        let fixed = iface.value_reference("solver.fixed_step").unwrap();
        for m in [1, 2] {
            let name = CString::new(id.as_str()).unwrap();
            let guid = CString::new(e.guid).unwrap();
            unsafe {
                let c = fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), ptr::null(), &cb, 0, 0);
                assert!(!c.is_null());
                assert_eq!(fmi2SetupExperiment(c, 1, 1e-8, 0.0, 0, 0.0), fmi2OK);
                assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
                assert_eq!(fmi2SetInteger(c, &method, 1, &m), fmi2OK);
                // Small enough for the stiffest shipped FMU (MobileFlex3's 5.9 kHz modes).
                assert_eq!(fmi2SetReal(c, &fixed, 1, &1e-5), fmi2OK);
                assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
                assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 0), fmi2OK);
                let mut t = 1e-3;
                let mut total = 0;
                for k in 0..2000 {
                    // Around the start values (GoughStewart starts at holding forces,
                    // controllers at the robot's home signals).
                    let vals: Vec<f64> = (0..inputs.len())
                        .map(|i| start[i] + 0.1 * ((k + i) as f64).sin())
                        .collect();
                    assert_eq!(
                        fmi2SetReal(c, inputs.as_ptr(), inputs.len(), vals.as_ptr()),
                        fmi2OK
                    );
                    // Communication steps of changing size, as a variable-step master makes.
                    let h = [1e-3, 2e-3, 5e-4][k % 3];
                    let mut status = fmi2OK;
                    let step_allocations = allocations(|| status = fmi2DoStep(c, t, h, 0));
                    if status == fmi2Discard && k >= 100 {
                        // A parallel robot open loop leaves its workspace after a while: a
                        // discard of the model's domain (whose message is allocated), not a
                        // step of this test.
                        break;
                    }
                    total += step_allocations;
                    assert_eq!(status, fmi2OK, "{id}, solver.method = {m}, step {k}");
                    t += h;
                }
                assert_eq!(
                    total, 0,
                    "{id}, solver.method = {m}: {total} heap allocations in up to 2000 doSteps"
                );
                fmi2FreeInstance(c);
            }
        }
    }
}
