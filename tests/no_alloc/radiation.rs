//! No-allocation checks for `radiation/`.

#[test]
fn planck_allocates_nothing() {
    let wn: Vec<f64> = (0..500).map(|i| 1800.0 + 16.0 * i as f64).collect();
    let temp: Vec<f64> = (0..61).map(|i| 500.0 + 20.0 * i as f64).collect();
    let mut out = vec![0.0; wn.len() * temp.len()];
    assert_no_alloc!("planck_wn", respect::planck_wn(2000.0, 1000.0));
    assert_no_alloc!("planck_wn_2d", respect::planck_wn_2d(&wn, &temp, &mut out));
}
