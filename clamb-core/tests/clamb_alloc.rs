//! Memory behaviour measured with a counting global allocator: processing a frame allocates
//! nothing (plans and buffers are made in `Clamb::new`), and the peak heap of `new` + `process`
//! stays under 3 MB in the flight configuration (binned to 510 x 510) and under 12 MB at full
//! resolution. One test function, so no other test thread allocates while it measures.

mod render;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use clamb_core::config::BodyConfig;
use clamb_core::{CancelToken, Clamb, ClambConfig, ClambMode};
use render::{ImageSphere, Noise, render_ortho, sun_from};

struct Counting;

static CURRENT: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
static COUNT: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            COUNT.fetch_add(1, Ordering::SeqCst);
            let now = CURRENT.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
            PEAK.fetch_max(now, Ordering::SeqCst);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        CURRENT.fetch_sub(layout.size(), Ordering::SeqCst);
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            COUNT.fetch_add(1, Ordering::SeqCst);
            CURRENT.fetch_sub(layout.size(), Ordering::SeqCst);
            let now = CURRENT.fetch_add(new_size, Ordering::SeqCst) + new_size;
            PEAK.fetch_max(now, Ordering::SeqCst);
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Peak heap above the current level while running `f`, and the allocations it made.
fn measure<T>(f: impl FnOnce() -> T) -> (T, usize, usize) {
    let base = CURRENT.load(Ordering::SeqCst);
    PEAK.store(base, Ordering::SeqCst);
    let count = COUNT.load(Ordering::SeqCst);
    let out = f();
    (
        out,
        PEAK.load(Ordering::SeqCst) - base,
        COUNT.load(Ordering::SeqCst) - count,
    )
}

#[test]
fn frames_allocate_nothing_and_peak_heap_is_bounded() {
    let sun = sun_from(80.0, 30.0);
    let image = render_ortho(
        1020,
        1020,
        &[ImageSphere {
            x: 480.3,
            y: 530.8,
            r: 220.0,
            albedo_dn: 200.0,
        }],
        sun,
        2,
        &Noise {
            background_dn: 3.0,
            sigma_dn: 2.0,
            seed: 7,
        },
    );
    let cancel = CancelToken::new();
    let cases = [
        (
            "flight (improved, binned 510 x 510)",
            ClambConfig::flight(),
            Some(3_000_000),
        ),
        (
            "full resolution (improved)",
            ClambConfig::default(),
            Some(12_000_000),
        ),
        (
            "full resolution (paper)",
            ClambConfig {
                mode: ClambMode::Paper,
                ..ClambConfig::default()
            },
            None,
        ),
        (
            "flight (paper)",
            ClambConfig {
                mode: ClambMode::Paper,
                ..ClambConfig::flight()
            },
            None,
        ),
    ];
    for (name, mut config, limit) in cases {
        config.didymos = BodyConfig::sphere(765.0);
        let ((clamb, first), peak, _) = measure(|| {
            let mut clamb = Clamb::new(&config, 1020, 1020).unwrap();
            let first = clamb.process(&image, Some(sun), &cancel).unwrap();
            (clamb, first)
        });
        let mut clamb = clamb;
        let (second, _, frame_allocations) =
            measure(|| clamb.process(&image, Some(sun), &cancel).unwrap());
        println!(
            "{name}: peak heap of new + process {:.2} MB, allocations per frame {frame_allocations}, \
             centre ({:.2}, {:.2})",
            peak as f64 / 1e6,
            second.centre_x,
            second.centre_y
        );
        assert_eq!(frame_allocations, 0, "{name}: a frame allocated");
        assert_eq!(first.centre_x, second.centre_x, "{name}: deterministic");
        if let Some(limit) = limit {
            assert!(peak < limit, "{name}: peak {peak} bytes over {limit}");
        }
    }

    // Didymos on a rough limb (its fit RMS was 3.3 px in a temporary print), so the silhouette is
    // sized by the cusps (pole told) or the lit area (no pole) and the limb is refitted; that
    // path reuses the fitter's buffers.
    let rough = render::bite_limb(&image, (480.3, 530.8, 220.0), 3);
    for pole in [Some(clamb_core::Vec3::new(0.0, -0.6, -0.8)), None] {
        let mut clamb = Clamb::new(&ClambConfig::default(), 1020, 1020).unwrap();
        let first = clamb
            .process_with_pole(&rough, Some(sun), pole, &cancel)
            .unwrap();
        let (second, _, frame_allocations) = measure(|| {
            clamb
                .process_with_pole(&rough, Some(sun), pole, &cancel)
                .unwrap()
        });
        println!(
            "rough limb, pole {pole:?}: allocations per frame {frame_allocations}, centre \
             ({:.2}, {:.2})",
            second.centre_x, second.centre_y
        );
        assert_eq!(second.pole, pole);
        assert_eq!(
            frame_allocations, 0,
            "rough limb, pole {pole:?}: a frame allocated"
        );
        assert_eq!(first.centre_x, second.centre_x, "rough limb: deterministic");
    }
}
