//! Benchmarks of the built-in road: building the default 1 km profile (harmonics, grid-size
//! estimate, inverse FFT synthesis) and one O(1) quintic height-and-slope evaluation.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use escooter::model::road::{RoadParams, RoadProfile};

fn road(c: &mut Criterion) {
    let params = RoadParams::default();
    let mut group = c.benchmark_group("road");
    group.sample_size(20);
    group.bench_function("build_1km_default", |b| {
        b.iter(|| RoadProfile::new(black_box(&params)).expect("default road builds"))
    });
    let profile = RoadProfile::new(&params).expect("default road builds");
    // Walk along the road so successive calls hit different cache lines, as a ride does.
    let mut s = 0.0_f64;
    group.bench_function("height_and_slope", |b| {
        b.iter(|| {
            s += 0.137;
            profile.height_and_slope(black_box(s))
        })
    });
    group.finish();
}

criterion_group!(benches, road);
criterion_main!(benches);
