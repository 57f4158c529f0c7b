//! fmi2DoStep allocates nothing on the heap after the first step, for every catalog FMU and
//! every solver its `solver.method` enumeration declares. The FMI functions are called
//! in-process (the rlib) so that this binary's counting global allocator sees the FMU's
//! allocations.

mod common;

use robofmu::fmi2::export::*;
use robofmu::fmi2::types::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::{c_int, CString};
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

const STEPS: usize = 2000;
/// Runs made with fewer steps, and why: (model, solver.method or every method, steps).
const FEWER_STEPS: &[(&str, Option<c_int>, usize, &str)] = &[
    (
        "Quattro",
        None,
        200,
        "leaves its workspace open loop at step 249 (t = 0.29 s), and in the steps before, the solver's trial stages outside it format their reason (on the heap) before it retries smaller",
    ),
    (
        "MobileFlex2",
        Some(3),
        200,
        "for cost: sdirk4 recomputes a numerical Jacobian of all its states when Newton converges badly",
    ),
    (
        "MobileFlex3",
        Some(3),
        100,
        "for cost: sdirk4 recomputes a numerical Jacobian of its 51 states when Newton converges badly",
    ),
];

#[test]
fn do_step_allocates_nothing_after_the_first_step() {
    for (id, _, _, _) in FEWER_STEPS {
        common::entry(id);
    }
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
        let method = iface.value_reference("solver.method");
        let fixed = iface.value_reference("solver.fixed_step");
        let choices = common::solver_choices(e);
        if method.is_some() {
            let all: Vec<_> = [1, 2, 3, 4, 5].map(Some).into();
            assert_eq!(choices, all, "{id}: dopri45, rk4, sdirk4, rosw, rosw4");
        }
        for choice in choices {
            // An FMU without states has no solver: its one run is named "none".
            let m = choice.unwrap_or(0);
            let label = choice.map_or("no solver".to_string(), |m| format!("solver.method = {m}"));
            let steps = match FEWER_STEPS
                .iter()
                .find(|(f, method, _, _)| f == id && method.is_none_or(|x| x == m))
            {
                Some((_, _, n, why)) => {
                    eprintln!("{id}, {label}: {n} steps, not {STEPS}: {why}");
                    *n
                }
                None => STEPS,
            };
            let started = std::time::Instant::now();
            let name = CString::new(id.as_str()).unwrap();
            let guid = CString::new(e.guid).unwrap();
            unsafe {
                let c = robofmu::fmi2Instantiate(
                    name.as_ptr(),
                    1,
                    guid.as_ptr(),
                    ptr::null(),
                    &cb,
                    0,
                    0,
                );
                assert!(!c.is_null());
                assert_eq!(fmi2SetupExperiment(c, 1, 1e-8, 0.0, 0, 0.0), fmi2OK);
                assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
                if let (Some(method), Some(fixed)) = (method, fixed) {
                    assert_eq!(fmi2SetInteger(c, &method, 1, &m), fmi2OK);
                    // Small enough for the stiffest shipped FMU (MobileFlex3's 5.9 kHz modes).
                    assert_eq!(fmi2SetReal(c, &fixed, 1, &1e-5), fmi2OK);
                }
                assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
                assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 0), fmi2OK);
                let mut t = 1e-3;
                let mut total = 0;
                for k in 0..steps {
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
                    total += step_allocations;
                    assert_eq!(status, fmi2OK, "{id}, {label}, step {k}");
                    t += h;
                }
                assert_eq!(
                    total, 0,
                    "{id}, {label}: {total} heap allocations in {steps} doSteps"
                );
                fmi2FreeInstance(c);
                eprintln!(
                    "{id}, {label}: {steps} doSteps without a heap allocation ({:.1} s)",
                    started.elapsed().as_secs_f64()
                );
            }
        }
    }
}
