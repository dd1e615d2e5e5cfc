#[test]
fn probe() {
    use normal_rtl::unit::*;
    for rule in [StopRule::Relative, StopRule::Absolute] {
    let mut c = Config::default(); c.params.stop_rule = rule;
    let hw = Hardware::new(&c).unwrap();
    for eps in [0.0, 0.002, 0.005, 0.01, 0.015, 0.02, 0.03] {
        let hy = (3.0f64 * 0.001 * (1.0 + eps / 2.0)).sqrt();
        let p: [[f32;3];9] = std::array::from_fn(|i| [(0.5 + (i/3) as f64 * 0.2) as f32, (0.5 + (i%3) as f64 * hy) as f32, 0.0]);
        let o = hw.untimed(&p);
        println!("{rule:?} {eps}: {:?} {} {} {:?}", o.normal(), o.iterations, o.status, o.cycles.total);
    }
    }
}
