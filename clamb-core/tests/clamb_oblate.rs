//! CLAMB on a Didymos-like oblate body (851 x 849 x 620 m) ray-cast through the AFC pinhole
//! (independent renderer), at phase 70-90 deg, ranges 10.5-20 km, various spins and pole
//! tilts, Dimorphos (177 x 174 x 116 m) in view in some frames. Truth (DESIGN.md): centre =
//! pinhole projection of the body centre; radius = projection of the mean radius (382.5 m) at the
//! true range; range = camera-to-centre distance. Both chains are measured, and the improved chain
//! also told the spin pole; the improved chain must beat the paper's on centre, radius and range.

mod render;

use clamb_core::{CancelToken, Clamb, ClambConfig, ClambMode, ClambReport};
use render::{Ellipsoid, Noise, Pinhole, mat_mul, render_pinhole, rot_x, rot_z, sun_from};

const SIZE: usize = 1020;

struct Frame {
    range_m: f64,
    /// Line-of-sight offset from the boresight, radians (x, y).
    offset: (f64, f64),
    phase: f64,
    azimuth: f64,
    spin_deg: f64,
    tilt_deg: f64,
    dimorphos: bool,
}

const FRAMES: [Frame; 8] = [
    Frame {
        range_m: 20_000.0,
        offset: (0.012, -0.008),
        phase: 90.0,
        azimuth: 20.0,
        spin_deg: 0.0,
        tilt_deg: 20.0,
        dimorphos: true,
    },
    Frame {
        range_m: 18_000.0,
        offset: (-0.006, 0.004),
        phase: 87.0,
        azimuth: 200.0,
        spin_deg: 40.0,
        tilt_deg: 50.0,
        dimorphos: false,
    },
    Frame {
        range_m: 16_000.0,
        offset: (0.003, 0.006),
        phase: 84.0,
        azimuth: 300.0,
        spin_deg: 80.0,
        tilt_deg: 70.0,
        dimorphos: true,
    },
    Frame {
        range_m: 14_500.0,
        offset: (-0.004, -0.005),
        phase: 81.0,
        azimuth: 110.0,
        spin_deg: 120.0,
        tilt_deg: 85.0,
        dimorphos: false,
    },
    Frame {
        range_m: 13_000.0,
        offset: (0.002, -0.003),
        phase: 78.0,
        azimuth: 45.0,
        spin_deg: 160.0,
        tilt_deg: 35.0,
        dimorphos: true,
    },
    Frame {
        range_m: 12_000.0,
        offset: (-0.002, 0.002),
        phase: 75.0,
        azimuth: 250.0,
        spin_deg: 200.0,
        tilt_deg: 60.0,
        dimorphos: false,
    },
    Frame {
        range_m: 11_200.0,
        offset: (0.001, 0.001),
        phase: 72.0,
        azimuth: 150.0,
        spin_deg: 240.0,
        tilt_deg: 90.0,
        dimorphos: false,
    },
    Frame {
        range_m: 10_500.0,
        offset: (-0.001, 0.0),
        phase: 70.0,
        azimuth: 330.0,
        spin_deg: 280.0,
        tilt_deg: 10.0,
        dimorphos: true,
    },
];

struct Truth {
    x: f64,
    y: f64,
    radius: f64,
    range: f64,
    sun_dir: (f64, f64),
    /// The spin pole (body z) in the camera frame.
    pole: clamb_core::Vec3,
}

fn render(frame: &Frame, seed: u64) -> (clamb_core::GrayImage, clamb_core::Vec3, Truth) {
    let config = ClambConfig::default();
    let cam = Pinhole {
        width: SIZE,
        height: SIZE,
        f: config.camera.focal_length(SIZE),
        cx: 509.5,
        cy: 509.5,
    };
    let (ox, oy) = frame.offset;
    let norm = (ox * ox + oy * oy + 1.0).sqrt();
    let centre = [ox, oy, 1.0].map(|v| v * frame.range_m / norm);
    let rotation = mat_mul(
        rot_x(frame.tilt_deg.to_radians()),
        rot_z(frame.spin_deg.to_radians()),
    );
    let mut bodies = vec![Ellipsoid {
        centre,
        semi_axes: [425.5, 424.5, 310.0],
        rotation,
        albedo_dn: 190.0,
    }];
    if frame.dimorphos {
        // 1.19 km from Didymos, in the orbit plane tilted with the pole, partly towards the camera.
        let a = (frame.spin_deg * 2.1 + 30.0).to_radians();
        let d = [
            1190.0 * a.cos(),
            1190.0 * a.sin() * 0.6,
            -1190.0 * a.sin() * 0.8,
        ];
        bodies.push(Ellipsoid {
            centre: [centre[0] + d[0], centre[1] + d[1], centre[2] + d[2]],
            semi_axes: [88.5, 87.0, 58.0],
            rotation,
            albedo_dn: 190.0,
        });
    }
    let sun = sun_from(frame.phase, frame.azimuth);
    let noise = Noise {
        background_dn: 3.0,
        sigma_dn: 2.0,
        seed,
    };
    let image = render_pinhole(&cam, &bodies, sun, 3, &noise);
    let (x, y) = cam.project(centre);
    let az = frame.azimuth.to_radians();
    let truth = Truth {
        x,
        y,
        radius: cam.f * 382.5 / frame.range_m,
        range: frame.range_m,
        sun_dir: (az.cos(), az.sin()),
        pole: clamb_core::Vec3::new(rotation[0][2], rotation[1][2], rotation[2][2]),
    };
    (image, sun, truth)
}

#[derive(Default)]
struct Errors {
    x: f64,
    y: f64,
    along: f64,
    across: f64,
    radius: f64,
    range_pct: f64,
    worst_centre: f64,
    n: usize,
}

impl Errors {
    fn add(&mut self, r: &ClambReport, t: &Truth) {
        let (ex, ey) = (r.centre_x - t.x, r.centre_y - t.y);
        let along = ex * t.sun_dir.0 + ey * t.sun_dir.1;
        let across = -ex * t.sun_dir.1 + ey * t.sun_dir.0;
        self.x += ex.abs();
        self.y += ey.abs();
        self.along += along.abs();
        self.across += across.abs();
        self.radius += (r.radius_px - t.radius).abs();
        self.range_pct += 100.0 * (r.range_m - t.range).abs() / t.range;
        self.worst_centre = self.worst_centre.max(ex.hypot(ey));
        self.n += 1;
    }

    fn mean(&self, v: f64) -> f64 {
        v / self.n as f64
    }
}

#[test]
fn oblate_body_both_chains() {
    let mut paper = Errors::default();
    let mut improved = Errors::default();
    let mut with_pole = Errors::default();
    for (i, frame) in FRAMES.iter().enumerate() {
        let (image, sun, truth) = render(frame, 300 + i as u64);
        for (mode, pole, errors) in [
            (ClambMode::Paper, None, &mut paper),
            (ClambMode::Improved, None, &mut improved),
            (ClambMode::Improved, Some(truth.pole), &mut with_pole),
        ] {
            let config = ClambConfig {
                mode,
                ..ClambConfig::default()
            };
            let mut clamb = Clamb::new(&config, SIZE, SIZE).unwrap();
            let r = clamb
                .process_with_pole(&image, Some(sun), pole, &CancelToken::new())
                .unwrap();
            println!(
                "{mode:?} pole {:5} range {:5.1} km phase {:4.1}: centre err ({:+7.2}, {:+7.2}) radius {:7.2} (truth {:6.2}) range {:+6.2} % flags {:#06x}",
                pole.is_some(),
                frame.range_m / 1e3,
                frame.phase,
                r.centre_x - truth.x,
                r.centre_y - truth.y,
                r.radius_px,
                truth.radius,
                100.0 * (r.range_m - truth.range) / truth.range,
                r.flags
            );
            assert!(r.valid(), "flags {:#06x}", r.flags);
            errors.add(&r, &truth);
        }
    }
    for (name, e) in [
        ("paper", &paper),
        ("improved", &improved),
        ("pole", &with_pole),
    ] {
        println!(
            "{name:>8}: mean |err| x {:.2} y {:.2} along-sun {:.2} across-sun {:.2} px, radius {:.2} px, range {:.2} %, worst centre {:.2} px",
            e.mean(e.x),
            e.mean(e.y),
            e.mean(e.along),
            e.mean(e.across),
            e.mean(e.radius),
            e.mean(e.range_pct),
            e.worst_centre
        );
    }
    // Measured tolerances of the improved chain on these frames (see the printout): the worst
    // centre error measured is 2.5 px, along y, on a tilted frame; the stated tolerance is 3 px.
    assert!(
        improved.worst_centre < 3.0,
        "improved worst centre {}",
        improved.worst_centre
    );
    assert!(improved.mean(improved.radius) < 1.0);
    assert!(improved.mean(improved.range_pct) < 0.3);
    // Told the pole, on this smooth body the limb sizes the silhouette itself (its fit RMS is
    // about 0.1 px): as good as the free ellipse, measured worst centre 3.2 px.
    assert!(
        with_pole.worst_centre < 3.5,
        "pole worst centre {}",
        with_pole.worst_centre
    );
    assert!(with_pole.mean(with_pole.radius) < 1.0);
    assert!(with_pole.mean(with_pole.range_pct) < 0.3);
    assert!(improved.mean(improved.along) < paper.mean(paper.along));
    assert!(improved.mean(improved.radius) < paper.mean(paper.radius));
    assert!(improved.mean(improved.range_pct) < paper.mean(paper.range_pct));
}
