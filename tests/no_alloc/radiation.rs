//! No-allocation checks for `radiation/`.

#[test]
fn planck_allocates_nothing() {
    let wn: Vec<f64> = (0..500).map(|i| 1800.0 + 16.0 * i as f64).collect();
    let temp: Vec<f64> = (0..61).map(|i| 500.0 + 20.0 * i as f64).collect();
    let mut out = vec![0.0; wn.len() * temp.len()];
    assert_no_alloc!("planck_wn", respect::planck_wn(2000.0, 1000.0));
    assert_no_alloc!("planck_wn Wien", respect::planck_wn(5e5, 1.0));
    assert_no_alloc!("planck_wn_dt", respect::planck_wn_dt(2000.0, 1000.0));
    assert_no_alloc!("planck_wl", respect::planck_wl(2.0, 1000.0));
    assert_no_alloc!("planck_wn_2d", respect::planck_wn_2d(&wn, &temp, &mut out));
    assert_no_alloc!(
        "planck_wn_dt_2d",
        respect::planck_wn_dt_2d(&wn, &temp, &mut out)
    );
    assert_no_alloc!("planck_wl_2d", respect::planck_wl_2d(&wn, &temp, &mut out));
    assert_no_alloc!(
        "planck_wn_2d error",
        respect::planck_wn_2d(&wn, &temp, &mut out[..3])
    );
}
