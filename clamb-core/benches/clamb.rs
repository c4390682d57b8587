//! CLAMB per-frame time on 1020 x 1020 frames (a Lambert sphere of radius 250 px at 80 deg phase,
//! with noise): improved chain at full resolution and in the flight configuration, and the
//! paper's chain; with the sphere's own body model (circle limb fit) and with Didymos' (ellipse
//! limb fit, free or from a given spin pole). Run: `cargo bench -p clamb-core --bench clamb -- --warm-up-time 1 --measurement-time 3`.

#[path = "../tests/render/mod.rs"]
mod render;

use clamb_core::config::BodyConfig;
use clamb_core::{CancelToken, Clamb, ClambConfig, ClambMode, GrayImage, Vec3};
use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, criterion_group, criterion_main};
use render::{ImageSphere, Noise, render_ortho, sun_from};

fn bench(c: &mut Criterion) {
    let sun = sun_from(80.0, 30.0);
    let image = render_ortho(
        1020,
        1020,
        &[ImageSphere {
            x: 480.3,
            y: 530.8,
            r: 250.0,
            albedo_dn: 200.0,
        }],
        sun,
        2,
        &Noise {
            background_dn: 3.0,
            sigma_dn: 2.0,
            seed: 11,
        },
    );
    let cancel = CancelToken::new();
    let configs = [
        ("improved_full_res_1020", ClambConfig::default()),
        (
            "improved_full_res_no_opening_1020",
            ClambConfig {
                opening: false,
                ..ClambConfig::default()
            },
        ),
        ("improved_flight_510", ClambConfig::flight()),
        (
            "paper_full_res_1020",
            ClambConfig {
                mode: ClambMode::Paper,
                ..ClambConfig::default()
            },
        ),
        (
            "paper_flight_510",
            ClambConfig {
                mode: ClambMode::Paper,
                ..ClambConfig::flight()
            },
        ),
    ];
    let mut group = c.benchmark_group("clamb");
    group.sample_size(10);
    for (name, mut config) in configs {
        config.didymos = BodyConfig::sphere(765.0);
        bench_one(&mut group, name, &config, &image, (sun, None), &cancel);
    }
    // Didymos' own body: the limb fit is the bounded-ratio ellipse, not the circle.
    bench_one(
        &mut group,
        "improved_full_res_ellipse_limb_1020",
        &ClambConfig::default(),
        &image,
        (sun, None),
        &cancel,
    );
    // Told the spin pole (tilted 20 deg towards the camera): the silhouette of known shape.
    bench_one(
        &mut group,
        "improved_full_res_pole_1020",
        &ClambConfig::default(),
        &image,
        (sun, Some(Vec3::new(0.0, -0.34, -0.94))),
        &cancel,
    );
    // On a rough limb (as in tests/clamb_alloc.rs) the silhouette is sized by the cusps (pole told) or the
    // lit area (no pole), then the limb is refitted.
    let rough = render::bite_limb(&image, (480.3, 530.8, 250.0), 3);
    for (name, pole) in [
        (
            "improved_full_res_pole_rough_limb_1020",
            Some(Vec3::new(0.0, -0.34, -0.94)),
        ),
        ("improved_full_res_ellipse_rough_limb_1020", None),
    ] {
        bench_one(
            &mut group,
            name,
            &ClambConfig::default(),
            &rough,
            (sun, pole),
            &cancel,
        );
    }
    group.finish();
    c.bench_function("clamb_new_improved_1020", |b| {
        b.iter(|| Clamb::new(&ClambConfig::default(), 1020, 1020).unwrap())
    });
}

fn bench_one(
    group: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    config: &ClambConfig,
    image: &GrayImage,
    (sun, pole): (Vec3, Option<Vec3>),
    cancel: &CancelToken,
) {
    let mut clamb = Clamb::new(config, 1020, 1020).unwrap();
    group.bench_function(name, |b| {
        b.iter(|| {
            clamb
                .process_with_pole(image, Some(sun), pole, cancel)
                .unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
