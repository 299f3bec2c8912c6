//! No-allocation checks for `atmosphere/`.

#[test]
fn temperature_profiles_allocate_nothing() {
    for n in [61usize, 1000] {
        let p: Vec<f64> = (0..n)
            .map(|i| 10f64.powf(-8.0 + 10.0 * i as f64 / (n - 1) as f64))
            .collect();
        let g = vec![2200.0; n];
        let mut t = vec![0.0; n];
        let mut j = vec![0.0; 6 * n];
        let gp = [-2.0, -1.0, 0.5, 0.3, 1200.0, 100.0];
        let mp = [-3.0, -4.0, 0.5, 1.0, 0.5, 1000.0];
        assert_no_alloc!("tp_guillot", respect::tp_guillot(&p, &gp, None, &mut t));
        assert_no_alloc!(
            "tp_guillot gravity",
            respect::tp_guillot(&p, &gp, Some(&g), &mut t)
        );
        assert_no_alloc!(
            "tp_guillot_jacobian",
            respect::tp_guillot_jacobian(&p, &gp, Some(&g), Some(&mut t), &mut j)
        );
        for smooth in [false, true] {
            assert_no_alloc!("tp_madhu", respect::tp_madhu(&p, &mp, smooth, &mut t));
            assert_no_alloc!(
                "tp_madhu_jacobian",
                respect::tp_madhu_jacobian(&p, &mp, smooth, Some(&mut t), &mut j)
            );
        }
        assert_no_alloc!("tp_isothermal", respect::tp_isothermal(&p, 1000.0, &mut t));
        assert_no_alloc!(
            "tp_isothermal_jacobian",
            respect::tp_isothermal_jacobian(&p, 1000.0, Some(&mut t), &mut j[..n])
        );
        assert_no_alloc!("gaussian_smooth", respect::gaussian_smooth(&mut t, 30.0));
        assert_no_alloc!("madhu_smoothing_sigma", respect::madhu_smoothing_sigma(&p));
        // error paths too
        assert_no_alloc!(
            "tp_madhu p1 > p3",
            respect::tp_madhu(&p, &[1.0, 0.0, 0.5, 1.0, 1.0, 1.0], true, &mut t)
        );
    }
}
