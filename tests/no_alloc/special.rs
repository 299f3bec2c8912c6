//! No-allocation checks for `special/`.

#[test]
fn expn_allocates_nothing() {
    let xs: Vec<f64> = (0..100).map(|i| 1e-3 * 1.2f64.powi(i)).collect();
    let mut out = vec![0.0; xs.len()];
    for n in [0, 1, 2, 3, 10] {
        for x in [1e-300, 0.7, 1.5, 30.0, 720.0] {
            assert_no_alloc!("expn", respect::expn(n, x));
        }
        assert_no_alloc!("expn_array", respect::expn_array(n, &xs, &mut out));
    }
    assert_no_alloc!(
        "expn_array error",
        respect::expn_array(1, &xs, &mut out[..3])
    );
}
