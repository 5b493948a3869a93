use escooter::model::{Inputs, Outputs, Params, Simulator};
fn main() {
    let p = Params::default();
    let t = std::time::Instant::now();
    let mut sim = Simulator::new(
        &p,
        Inputs {
            speed: 20.0 / 3.6,
            ..Default::default()
        },
        0.0,
    )
    .unwrap();
    println!("init {:?}", t.elapsed());
    let t = std::time::Instant::now();
    for _ in 0..180 {
        sim.advance(1.0).unwrap();
    }
    println!("180 s in {:?}", t.elapsed());
    println!("{:#?}", Outputs::of(&sim));
}
