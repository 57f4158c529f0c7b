//! Operation count of one evaluation of the equations of motion against Korayem & Shafei's Table 1
//! (mobile base) and its growth in n and m (Korayem & Shafei's Figs. 3–4); the counting number and the
//! fit are in `op_count.rs`.

use super::op_count::*;

#[test]
fn operation_counts_against_seed_table_1() {
    for (n, m) in [(2usize, 1usize), (2, 2), (3, 2), (4, 3)] {
        let mdl = paper_case(n, m).unwrap();
        let (eq, full) = count(&mdl);
        let (tp, ts) = (
            polynomial(&TABLE1_PRODUCTS, n, m),
            polynomial(&TABLE1_SUMS, n, m),
        );
        eprintln!(
            "(n, m) = ({n}, {m}): equations raw {} products {} sums; non-trivial {} products \
             {} sums; {} div, {} sin_cos/sqrt | Korayem & Shafei, Table 1: {tp} products {ts} sums | \
             with Cholesky solve (non-trivial): {} products {} sums {} div {} sqrt+sin_cos",
            eq.mul,
            eq.add,
            eq.products(),
            eq.sums(),
            eq.div,
            eq.transcendental,
            full.products(),
            full.sums(),
            full.div,
            full.transcendental
        );
        // The counting number must give the same result as f64 (the count is of the real
        // computation).
        let mut ws = mdl.workspace();
        let (theta, u, q) = generic_state(&mdl);
        let mut a = vec![0.0; u.len()];
        mdl.kernel()
            .forward_dynamics(&mut ws, &theta, &u, &q, &mut a)
            .unwrap();
        let k = mdl.kernel().convert::<Counted>();
        let mut wc = k.workspace();
        let wrap = |v: &[f64]| v.iter().map(|&x| Counted::new(x)).collect::<Vec<_>>();
        let mut b = wrap(&a);
        k.forward_dynamics(&mut wc, &wrap(&theta), &wrap(&u), &wrap(&q), &mut b)
            .unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(*x, y.v);
        }
        // Sanity of the count itself: the solve adds work, trivial operations are a part.
        assert!(eq.mul > eq.products() && full.products() > eq.products() && full.div > 0);
    }
}

/// The growth of the count (Korayem & Shafei's Figs. 3–4): exactly a polynomial of Table 1's form
/// from n = 3 on (see `POLYNOMIAL_FROM_N`), checked on the grid and predicted off it.
#[test]
fn operation_count_growth_is_polynomial_of_table_1_form() {
    let rows = growth(&growth_grid()).unwrap();
    eprintln!("{}", report(&rows));
    let (fp, fs) = fit_rows(&rows);
    let dev = |r: &GrowthRow| {
        (
            r.equations.products() as f64 - polynomial(&fp, r.n, r.m),
            r.equations.sums() as f64 - polynomial(&fs, r.n, r.m),
        )
    };
    // 15 grid points for 9 coefficients, and 4 points the fit has not seen (m = 4..6 beyond
    // n = 3, n = 8): a count that is not of this form would miss some by whole operations.
    let unseen = growth(&[(4, 4), (5, 5), (6, 6), (8, 3)]).unwrap();
    for r in rows
        .iter()
        .filter(|r| r.n >= POLYNOMIAL_FROM_N)
        .chain(&unseen)
    {
        let (dp, ds) = dev(r);
        assert!(
            dp.abs() < 0.5 && ds.abs() < 0.5,
            "({}, {}): count - fit = {dp} products, {ds} sums",
            r.n,
            r.m
        );
    }
    // Below n = 3 the count is smaller than the polynomial by an amount affine in m (fewer
    // links with a dense twist): zero second differences in m, negative.
    for n in 1..POLYNOMIAL_FROM_N {
        let d: Vec<(f64, f64)> = rows.iter().filter(|r| r.n == n).map(dev).collect();
        assert!(d.len() >= 3 && d.iter().all(|&(p, s)| p < -0.5 && s < -0.5));
        for w in d.windows(3) {
            let second = |f: fn(&(f64, f64)) -> f64| f(&w[0]) - 2.0 * f(&w[1]) + f(&w[2]);
            assert!(second(|x| x.0).abs() < 0.5 && second(|x| x.1).abs() < 0.5);
        }
    }
    // Ratio ours/Table 1 over the grid: within 0.1..0.9 everywhere, below 0.45 from n = 2,
    // and falling with n at constant m (Table 1 has 475.5 n², we have 10.5 n²).
    for r in &rows {
        let (tp, ts) = r.table1();
        let (rp, rs) = (
            r.equations.products() as f64 / tp,
            r.equations.sums() as f64 / ts,
        );
        assert!((0.1..0.9).contains(&rp) && (0.1..0.9).contains(&rs));
        if r.n >= 2 {
            assert!(rp < 0.45 && rs < 0.45, "({}, {}): {rp} {rs}", r.n, r.m);
        }
    }
    for m in 1..=3 {
        let ratio: Vec<f64> = rows
            .iter()
            .filter(|r| r.m == m && r.n >= 2)
            .map(|r| r.equations.products() as f64 / r.table1().0)
            .collect();
        assert!(ratio.windows(2).all(|w| w[1] < w[0]), "m = {m}: {ratio:?}");
    }
    // The leading term (I(Θ) from n(1+m)+2 unit quasi-accelerations, each through ~n links at
    // O(m) work per link) grows more slowly than Table 1's 42 n²m².
    assert!(fp[0] > 0.0 && fp[0] < TABLE1_PRODUCTS[0] / 4.0);
}
