#[test]
fn probe() {
    use normal_rtl::unit::*;
    let hw = Hardware::new(&Config::default()).unwrap();
    let st = hw.statics();
    let d = &st.design;
    println!("signals {:?}", d.signals);
    for r in &d.regs { print!("{}:{}:{} ", r.name, r.bits, r.group); } println!();
    for r in &d.cores { print!("{}:{} ", r.name, r.group); } println!();
    for (r, b) in d.counters.iter().zip(st.counter_bits()) { print!("{}:{}:{} ", r.name, b, r.group); } println!();
    for r in &d.statuses { print!("{} ", r.name); } println!();
    println!("{} states: {:?}", d.states.len(), d.states.iter().map(|s| s.name).collect::<Vec<_>>());
    let c = &st.children()[0];
    let cd = &c.design;
    println!("child signals {:?}", cd.signals);
    for r in &cd.regs { print!("{}:{}:{} ", r.name, r.bits, r.group); } println!();
    for r in &cd.cores { print!("{}:{} ", r.name, r.group); } println!();
    for (r, b) in cd.counters.iter().zip(c.counter_bits()) { print!("{}:{}:{} ", r.name, b, r.group); } println!();
    for r in &cd.statuses { print!("{} ", r.name); } println!();
    println!("{:?}", cd.states.iter().map(|s| s.name).collect::<Vec<_>>());
    for r in normal_rtl::thesis::regions() { let o = hw.untimed(&r.points); println!("{} {:?}", r.id, o); }
}
