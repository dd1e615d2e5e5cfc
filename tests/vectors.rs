#[test]
fn probe() {
    use normal_rtl::unit::*;
    let hw = Hardware::new(&Config::default()).unwrap();
    for (hx, hy) in [(0.2f64, 0.003f64.sqrt()), (0.2, 0.05), (0.3, 0.06), (0.2083, 0.0548)] {
        let p: [[f32;3];9] = std::array::from_fn(|i| [((i/3) as f64 * hx) as f32, ((i%3) as f64 * hy) as f32, 0.0]);
        let o = hw.untimed(&p);
        println!("{hx} {hy}: {:?} {:?}", o.normal(), o);
    }
}
