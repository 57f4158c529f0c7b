//! One instance per thread: 8 threads step their own instance of an FMU in parallel for
//! 10,000 steps each, and every result is bit-identical to the same run made alone, one after
//! another. The FMUs covered are those of `OPEN_LOOP` (tests/common), every other catalog FMU
//! is named there with the reason; the ones left out for cost run 200 steps per thread.

mod common;

use common::*;
use std::sync::atomic::{AtomicUsize, Ordering};

const THREADS: usize = 8;
const STEPS: usize = 10_000;
const FEWER_STEPS: usize = 200;

static NEXT_ENV: AtomicUsize = AtomicUsize::new(70_000);

/// Run `k` of an FMU: its own input profile, so that the eight runs differ. Returns every
/// output and time as raw bits.
fn run(api: &Api, e: &robofmu::fmi2::catalog::FmuEntry, k: usize, steps: usize) -> Vec<u64> {
    let s = Session::initialised(
        api,
        e,
        NEXT_ENV.fetch_add(1, Ordering::SeqCst),
        Some(1e-6),
        &[],
        &[],
    );
    let u = s.input_vrs();
    let start = e.interface.start_values().inputs;
    for n in 0..steps {
        let t = n as f64 * 1e-3;
        let vals: Vec<f64> = (0..u.len())
            .map(|i| start[i] + 2e-3 * (k as f64 + 1.0) * ((i + 1) as f64 * t).sin())
            .collect();
        assert_eq!(s.set_real(&u, &vals), OK);
        assert_eq!(s.do_step(t, 1e-3), OK, "{}: {:?}", s.id(), s.log());
    }
    s.observe().iter().map(|v| v.to_bits()).collect()
}

/// Each FMU's eight runs in threads against the same runs one after another.
fn threads_equal_sequential(entries: &[&robofmu::fmi2::catalog::FmuEntry], steps: usize) {
    let fmi = Fmi::load();
    let api = fmi.api();
    for e in entries {
        let alone: Vec<Vec<u64>> = (0..THREADS).map(|k| run(&api, e, k, steps)).collect();
        let parallel: Vec<Vec<u64>> = std::thread::scope(|sc| {
            let hs: Vec<_> = (0..THREADS)
                .map(|k| {
                    let api = &api;
                    sc.spawn(move || run(api, e, k, steps))
                })
                .collect();
            hs.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for k in 0..THREADS {
            assert_eq!(
                parallel[k], alone[k],
                "{}: thread {k} differs from its run alone",
                e.interface.model_identifier
            );
        }
        // The runs really differ from each other (their inputs differ), or equality would prove
        // nothing.
        if e.interface.n_inputs > 0 {
            assert_ne!(alone[0], alone[1], "{}", e.interface.model_identifier);
        }
        eprintln!(
            "{}: {THREADS} threads x {steps} steps, bit-identical to the sequential runs",
            e.interface.model_identifier
        );
    }
}

#[test]
fn eight_threads_in_parallel_equal_the_same_runs_one_after_another() {
    let test = "eight_threads_in_parallel_equal_the_same_runs_one_after_another";
    threads_equal_sequential(&OPEN_LOOP.entries(test), STEPS);
}

#[test]
fn eight_threads_in_parallel_equal_the_same_runs_fewer_steps_for_the_costly_fmus() {
    let test = "eight_threads_in_parallel_equal_the_same_runs_fewer_steps_for_the_costly_fmus";
    threads_equal_sequential(&OPEN_LOOP.fewer_steps_entries(test), FEWER_STEPS);
}
