mod common;
use common::*;
#[test]
fn probe() {
    for (cx, cy, r, ph, az) in [(431.3, 562.8, 180.0, 60.0, 30.0), (510.0, 510.0, 180.0, 60.0, 30.0), (431.3, 562.8, 180.0, 0.0, 0.0), (300.0,200.0,90.0,45.0,200.0)] {
        let sun = sun_at(ph, az);
        let (w, h) = if r < 100.0 { (512, 512) } else { (1020, 1020) };
        let image = lambert_sphere(w, h, cx, cy, r, sun, 220.0);
        for mode in [clamb_core::config::ClambMode::Paper, clamb_core::config::ClambMode::Improved] {
            let mut config = clamb_core::config::ClambConfig::default();
            config.mode = mode;
            let mut clamb = clamb_core::clamb::Clamb::new(&config, w, h).unwrap();
            let rep = clamb.process(&image, Some(clamb_core::Vec3::new(sun[0], sun[1], sun[2])), &clamb_core::CancelToken::new()).unwrap();
            println!("{mode:?} truth ({cx},{cy},{r}) got ({:.2},{:.2},{:.2}) coarse {:.1} flags {:#x}", rep.centre_x, rep.centre_y, rep.radius_px, rep.coarse_radius_px, rep.flags);
        }
    }
}
