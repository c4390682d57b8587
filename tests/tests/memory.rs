//! Memory per processing request (issue 16, ICD section 3.5 `[limits]`): the legal worst cases of
//! the default configuration run through the IPU, and what they took is returned to the
//! allocator when they end (the issue found a 65 535 x 128 KLT pair leaving 200 MB resident).
//!
//! - KLT on two 65 535 x 128 images: of every image the default limits admit, the one whose
//!   pyramids the ICD's estimate makes largest (the border of two tracking windows per side
//!   weighs most on a flat image), within the default `klt_max_pyramid_bytes`;
//! - CLAMB on a 4096 x 2048 8-bit image, the largest it may take: its pixels are exactly
//!   `clamb_max_pixels` and its record exactly `max_image_record_len` (a row more is refused).
//!
//! The IPU runs in this test binary, whose global allocator counts the live heap bytes and their
//! peak; resident memory (VmRSS) is read from /proc. This file holds one test, so no other test's
//! allocations mix in. The figures are printed (`--nocapture`).

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use clamb_core::{BitDepth, GrayImage};
use common::*;
use ipu_client::{IpuClient, Outcome, ProcessRequest, ProcessResult, image_parts};
use ipu_service::limits::klt_pyramid_bytes;
use pus::failure::{BusyResource, FailureNotice};
use pus::image_record::IMAGE_RECORD_HEADER_LEN;
use pus::time::CucTime;
use pus::tm::TmReport;

/// Counts the bytes the program holds from the system allocator, and the most it held.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

fn grew(bytes: usize) {
    let live = LIVE.fetch_add(bytes, Ordering::Relaxed) + bytes;
    PEAK.fetch_max(live, Ordering::Relaxed);
}

fn shrank(bytes: usize) {
    LIVE.fetch_sub(bytes, Ordering::Relaxed);
}

// SAFETY: every call is forwarded unchanged to the system allocator; the counters only watch.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract is passed on.
        let ptr = unsafe { System.alloc(layout) };
        if !ptr.is_null() {
            grew(layout.size());
        }
        ptr
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract is passed on.
        let ptr = unsafe { System.alloc_zeroed(layout) };
        if !ptr.is_null() {
            grew(layout.size());
        }
        ptr
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract is passed on.
        unsafe { System.dealloc(ptr, layout) };
        shrank(layout.size());
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: the caller's contract is passed on.
        let moved = unsafe { System.realloc(ptr, layout, new_size) };
        if !moved.is_null() {
            if new_size >= layout.size() {
                grew(new_size - layout.size());
            } else {
                shrank(layout.size() - new_size);
            }
        }
        moved
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

const MIB: f64 = (1 << 20) as f64;

/// Resident memory of this process, bytes (VmRSS of /proc/self/status).
fn resident() -> usize {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    let kib = status
        .lines()
        .find_map(|line| line.strip_prefix("VmRSS:"))
        .and_then(|rest| rest.trim().strip_suffix("kB"))
        .and_then(|kib| kib.trim().parse::<usize>().ok())
        .expect("a VmRSS line in kB");
    kib * 1024
}

/// What one request took: live heap before it, its peak above that, live heap and resident
/// memory after its 1,7 (signed: after minus before).
#[derive(Debug)]
struct Footprint {
    peak: usize,
    kept: isize,
    resident_kept: isize,
}

/// Runs `request` to its end and measures it. The client's pending TM is dropped on both sides of
/// the measurement, so only the IPU's (and the report's packet in its ST[15] store) remain.
async fn measure(obc: &mut IpuClient, request: ProcessRequest) -> (ProcessResult, Footprint) {
    obc.drain_pending();
    let (live, rss) = (LIVE.load(Ordering::Relaxed), resident());
    PEAK.store(live, Ordering::Relaxed);
    let result = obc.process(request).await.expect("the request completes");
    obc.drain_pending();
    let footprint = Footprint {
        peak: PEAK.load(Ordering::Relaxed) - live,
        kept: LIVE.load(Ordering::Relaxed) as isize - live as isize,
        resident_kept: resident() as isize - rss as isize,
    };
    (result, footprint)
}

/// A textured 8-bit image (a sum of slanted sinusoids, corners everywhere) moved by (`dx`, `dy`).
fn texture(width: usize, height: usize, dx: f32, dy: f32) -> GrayImage {
    let mut pixels = Vec::with_capacity(width * height);
    for y in 0..height {
        for x in 0..width {
            let (u, v) = (x as f32 - dx, y as f32 - dy);
            let value = 128.0
                + 40.0 * (0.21 * u + 0.13 * v).sin()
                + 35.0 * (0.05 * u - 0.31 * v).sin()
                + 30.0 * (0.37 * u + 0.29 * v).cos();
            pixels.push(value.round().clamp(0.0, 255.0) as u16);
        }
    }
    GrayImage::new(width, height, BitDepth::Eight, pixels).expect("a valid image")
}

/// What a request may leave on the heap: its TM in the ST[15] packet store (a few packets, one
/// of them, the 220,3, up to the 65 542-octet packet limit), and 1 MiB for the runtime's and the
/// client's own buffers. A request that kept its plans would leave its peak (165 MiB for the
/// KLT pair, 38 MiB for CLAMB, with `retain_plan_max_pixels` raised above the images).
const MAY_KEEP: isize = 2 * 65_542 + (1 << 20);

/// The checks of one request's footprint. `peak` is at most the configured bound (`limit`) and
/// at least `least`, so the request did build what the worst case builds.
fn check(what: &str, used: &Footprint, least: usize, limit: usize) {
    assert!(
        (least..=limit).contains(&used.peak),
        "{what}: peak {} B, expected {least} to {limit}",
        used.peak
    );
    assert!(
        used.kept <= MAY_KEEP,
        "{what}: {} B still allocated after the request",
        used.kept
    );
    // Resident memory: glibc keeps some freed blocks below its mmap threshold (at most 32 MiB
    // each) for reuse and unmaps the rest, so most of the peak, not all of it, leaves the
    // process (measured: +0.2 MiB after the KLT pair, +6 MiB after CLAMB).
    assert!(
        used.resident_kept < (used.peak / 2) as isize,
        "{what}: resident memory {:+} B after a peak of {} B",
        used.resident_kept,
        used.peak
    );
}

#[tokio::test]
async fn legal_worst_case_requests_return_their_memory_when_they_end() {
    let config = quiet_config();
    let limits = &config.limits;
    let (klt_w, klt_h) = (65_535, 128);
    let (clamb_w, clamb_h) = (4096, 2048);
    let pyramids = klt_pyramid_bytes(klt_w, klt_h, &config.klt);
    // Legal under the defaults, and the CLAMB image at both its bounds.
    assert!(klt_w * klt_h <= limits.klt_max_pixels);
    assert!(pyramids <= limits.klt_max_pyramid_bytes, "{pyramids}");
    assert_eq!(clamb_w * clamb_h, limits.clamb_max_pixels);
    assert_eq!(
        IMAGE_RECORD_HEADER_LEN + clamb_w * clamb_h,
        config.storage.max_image_record_len
    );
    let ipu = start_ipu_with(config.clone()).await;
    let mut obc = nominal(&ipu).await;

    // A row more than the largest CLAMB image: its record is refused at its first part (ICD
    // section 3.4: 1,2 0x0006, resource 3), so no larger image can be stored.
    let larger = GrayImage::new(
        clamb_w,
        clamb_h + 1,
        BitDepth::Eight,
        vec![0; clamb_w * (clamb_h + 1)],
    )
    .expect("a valid image");
    let first_part = image_parts(9, &larger, CucTime::new(0, 0), 65_000)
        .unwrap()
        .remove(0);
    drop(larger);
    let v = obc.execute(&first_part, WAIT).await.unwrap();
    assert_eq!(
        v.outcome,
        Outcome::Rejected(FailureNotice::Busy {
            resource: BusyResource::Reassembly
        })
    );
    assert_eq!(v.steps.len(), 1, "the 1,2 alone: {:?}", v.steps);

    // Warm-up on small images, so that what is made once per process (the worker's first
    // plans, the client's buffers, lazily set-up statics) exists before the measurements. A
    // small geometry's plans are kept by design; the first large request drops them.
    let sun = sun_at(60.0, 30.0);
    obc.upload_image(4, &texture(256, 256, 0.0, 0.0))
        .await
        .unwrap();
    obc.upload_image(5, &texture(256, 256, 1.6, -0.7))
        .await
        .unwrap();
    obc.process(ProcessRequest::klt(5, 4)).await.unwrap();
    let small = lambert_sphere(256, 256, 130.0, 120.0, 60.0, sun, 220.0);
    obc.upload_image(5, &small).await.unwrap();
    obc.process(ProcessRequest::clamb(5, sun_f32(sun)))
        .await
        .unwrap();
    for image_id in [4, 5] {
        execute_ok(&mut obc, &pus::tc::Telecommand::DeleteImage { image_id }).await;
    }

    obc.upload_image(1, &texture(klt_w, klt_h, 0.0, 0.0))
        .await
        .unwrap();
    obc.upload_image(2, &texture(klt_w, klt_h, 1.6, -0.7))
        .await
        .unwrap();
    let body = lambert_sphere(clamb_w, clamb_h, 2100.0, 1000.0, 600.0, sun, 220.0);
    obc.upload_image(3, &body).await.unwrap();
    drop(body);

    let (klt, klt_use) = measure(&mut obc, ProcessRequest::klt(2, 1)).await;
    assert!(
        matches!(klt.report, TmReport::Klt(_)),
        "{:?}",
        klt.verification.steps
    );
    drop(klt);
    let (clamb, clamb_use) = measure(&mut obc, ProcessRequest::clamb(3, sun_f32(sun))).await;
    let TmReport::Clamb(report) = clamb.report else {
        panic!("{:?}", clamb.report)
    };
    drop(clamb);
    println!(
        "KLT {klt_w} x {klt_h}: peak {:.1} MiB above the live heap before it (pyramid estimate \
         {:.1} MiB, bound {:.1} MiB), kept {:.2} MiB after, resident {:+.1} MiB",
        klt_use.peak as f64 / MIB,
        pyramids as f64 / MIB,
        limits.klt_max_pyramid_bytes as f64 / MIB,
        klt_use.kept as f64 / MIB,
        klt_use.resident_kept as f64 / MIB,
    );
    println!(
        "CLAMB {clamb_w} x {clamb_h}: peak {:.1} MiB, kept {:.2} MiB after, resident {:+.1} MiB \
         (centre {:?}, radius {})",
        clamb_use.peak as f64 / MIB,
        clamb_use.kept as f64 / MIB,
        clamb_use.resident_kept as f64 / MIB,
        report.centre,
        report.radius,
    );
    // The KLT pair's peak is its two pyramids (the ICD's estimate, which it may exceed by the
    // images' other work buffers, a few MiB) within the configured bound.
    check("KLT", &klt_use, pyramids / 2, limits.klt_max_pyramid_bytes);
    // CLAMB's bound is its pixels' (`clamb_max_pixels`), at a cost per pixel: 4.7 octets here
    // (39 MiB), 6.0 at 1020 x 1020 (README: 6.10 MB peak heap); 8 is the budget, and at least
    // one octet per pixel shows that the whole chain ran.
    let pixels = clamb_w * clamb_h;
    check("CLAMB", &clamb_use, pixels, 8 * limits.clamb_max_pixels);
    ipu.shutdown();
    ipu.stopped().await;
}
