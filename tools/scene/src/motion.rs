//! The true image motion of the surface between two frames, to judge a feature tracker (KLT)
//! with.
//!
//! Method: the pixel of the first frame is cast as an exact ray (through the inverse lens
//! distortion) onto the bodies' meshes, nearest hit first (Moller and Trumbore 1997, "Fast,
//! minimum storage ray-triangle intersection"); the hit is kept in its body's own frame, so it
//! moves with the body's spin or orbit; it is then placed in the second frame through that
//! frame's body attitudes and camera, projected and distorted. The truth is usable only where the
//! point is seen in both frames: it must be lit in both (the sun on its side of the facet, with
//! the interpolated normal the renderer shades with, and no facet of either body on the way to
//! the Sun), inside the second image, and the nearest surface along the second frame's ray
//! through it (not occluded). [`NoMotionTruth`] says which test a pixel failed.
//!
//! The ray casts find their candidate facets in bins of the projected facets: for the camera,
//! the front faces in undistorted pixel cells; for the Sun, the sun-facing faces in cells of the
//! plane across the sun direction (the first facet a ray from the surface towards the Sun
//! crosses on its way out of a closed body faces the Sun). This shares nothing with the
//! renderer's rasterised z-buffer and shadow maps beyond the meshes and the camera model, so it
//! also checks them.
//!
//! [`FlowMap`] holds the motion of every pixel, and reads and writes the Middlebury optical-flow
//! format (`.flo`, Baker et al. 2011, "A database and evaluation methodology for optical flow":
//! the float 202021.25, the width and the height as little-endian int32, then per pixel,
//! row-major, the displacement u (x) and v (y) as little-endian float32; 1e10 marks unknown
//! flow). OpenCV reads it with `cv2.readOpticalFlow`.

use clamb_core::Vec3;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::camera::Camera;
use super::render::PlacedBody;

/// Why a pixel of the first frame has no usable truth motion, in the order the tests apply.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NoMotionTruth {
    /// No body at this pixel (or the pixel is outside the first image).
    Sky,
    /// The surface point is not lit in the first frame (facet turned from the Sun, or shadowed).
    UnlitInFirst,
    /// The point is behind the second camera or outside the second image.
    OutsideSecond,
    /// A nearer surface hides the point in the second frame (or it faces away from the camera).
    OccludedInSecond,
    /// The point is not lit in the second frame.
    UnlitInSecond,
}

impl NoMotionTruth {
    /// Every reason, in order.
    pub const ALL: [NoMotionTruth; 5] = [
        Self::Sky,
        Self::UnlitInFirst,
        Self::OutsideSecond,
        Self::OccludedInSecond,
        Self::UnlitInSecond,
    ];

    /// The reason's name as JSON and CSV spell it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Sky => "sky",
            Self::UnlitInFirst => "unlit_in_first",
            Self::OutsideSecond => "outside_second",
            Self::OccludedInSecond => "occluded_in_second",
            Self::UnlitInSecond => "unlit_in_second",
        }
    }
}

/// A point on a body's surface, fixed to the body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// Which body, in the order the frame placed them (the scene generator: 0 Didymos,
    /// 1 Dimorphos).
    pub body: usize,
    /// The point in the body's frame, m.
    pub position: Vec3,
    /// The body's facet (triangle index) it lies on.
    pub facet: usize,
}

/// Facets binned by the cells of a plane their projected bounding boxes touch.
#[derive(Debug)]
struct FacetBins {
    origin: [f64; 2],
    cell: f64,
    cols: usize,
    rows: usize,
    /// Where each cell's facets start in `facets` (one more value than cells).
    starts: Vec<u32>,
    facets: Vec<u32>,
}

impl FacetBins {
    /// Bins `boxes` (global facet id, then x min, y min, x max, y max) over the region `lo` to
    /// `hi`, in cells the mean box's size (so that a facet touches a few cells), at most
    /// `max_side` cells along a side.
    fn new(boxes: &[(u32, [f64; 4])], lo: [f64; 2], hi: [f64; 2], max_side: usize) -> Self {
        if boxes.is_empty() || !(lo[0] <= hi[0] && lo[1] <= hi[1]) {
            // Nothing to bin: one empty cell.
            return Self {
                origin: [0.0; 2],
                cell: 1.0,
                cols: 1,
                rows: 1,
                starts: vec![0; 2],
                facets: Vec::new(),
            };
        }
        let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(f64::MIN_POSITIVE);
        let mean_side = boxes
            .iter()
            .map(|(_, b)| (b[2] - b[0]).max(b[3] - b[1]))
            .sum::<f64>()
            / boxes.len() as f64;
        let cell = mean_side.max(extent / max_side as f64);
        let cols = (((hi[0] - lo[0]) / cell).ceil() as usize).max(1);
        let rows = (((hi[1] - lo[1]) / cell).ceil() as usize).max(1);
        let mut bins = Self {
            origin: lo,
            cell,
            cols,
            rows,
            starts: vec![0; cols * rows + 1],
            facets: Vec::new(),
        };
        let ranges: Vec<_> = boxes
            .iter()
            .filter_map(|&(id, b)| bins.cell_range(b).map(|r| (id, r)))
            .collect();
        for &(_, [c0, r0, c1, r1]) in &ranges {
            for r in r0..=r1 {
                for c in c0..=c1 {
                    bins.starts[r * cols + c + 1] += 1;
                }
            }
        }
        for k in 1..bins.starts.len() {
            bins.starts[k] += bins.starts[k - 1];
        }
        let mut next = bins.starts.clone();
        bins.facets = vec![0; *bins.starts.last().expect("one start at least") as usize];
        for &(id, [c0, r0, c1, r1]) in &ranges {
            for r in r0..=r1 {
                for c in c0..=c1 {
                    let slot = &mut next[r * cols + c];
                    bins.facets[*slot as usize] = id;
                    *slot += 1;
                }
            }
        }
        bins
    }

    /// The cells (first column, first row, last column, last row) a box touches, if any.
    fn cell_range(&self, b: [f64; 4]) -> Option<[usize; 4]> {
        let to_cell = |v: f64, o: f64| ((v - o) / self.cell).floor();
        let (c0, r0) = (to_cell(b[0], self.origin[0]), to_cell(b[1], self.origin[1]));
        let (c1, r1) = (to_cell(b[2], self.origin[0]), to_cell(b[3], self.origin[1]));
        let (cols, rows) = (self.cols as f64, self.rows as f64);
        if !(c1 >= 0.0 && r1 >= 0.0 && c0 < cols && r0 < rows) {
            return None;
        }
        Some([
            c0.max(0.0) as usize,
            r0.max(0.0) as usize,
            c1.min(cols - 1.0) as usize,
            r1.min(rows - 1.0) as usize,
        ])
    }

    /// The facets whose boxes touch the cell of `p` (none outside the region).
    fn at(&self, p: [f64; 2]) -> &[u32] {
        match self.cell_range([p[0], p[1], p[0], p[1]]) {
            Some([c, r, _, _]) => {
                let k = r * self.cols + c;
                &self.facets[self.starts[k] as usize..self.starts[k + 1] as usize]
            }
            None => &[],
        }
    }
}

/// The distance along `dir` from `origin` at which the ray meets triangle `[a, b, c]`, if it
/// does (Moller-Trumbore; the barycentric bounds are widened by a hair so that a ray along an
/// edge shared by two facets hits one of them despite rounding).
fn ray_triangle(origin: Vec3, dir: Vec3, [a, b, c]: [Vec3; 3]) -> Option<f64> {
    const SLACK: f64 = 1e-9;
    let (e1, e2) = (b - a, c - a);
    let p = dir.cross(e2);
    let det = e1.dot(p);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let inv = 1.0 / det;
    let s = origin - a;
    let u = s.dot(p) * inv;
    if !(-SLACK..=1.0 + SLACK).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = dir.dot(q) * inv;
    if v < -SLACK || u + v > 1.0 + SLACK {
        return None;
    }
    Some(e2.dot(q) * inv)
}

/// One frame's bodies, camera and Sun, ready for ray casts.
pub struct SurfaceView<'a> {
    camera: Camera,
    bodies: [PlacedBody<'a>; 2],
    /// Each body's vertices in the camera frame.
    vertices: [Vec<Vec3>; 2],
    /// Global id of Dimorphos' first facet (Didymos' start at 0).
    second_offset: u32,
    /// Unit vector towards the Sun, camera frame.
    sun: Vec3,
    /// Front faces binned in undistorted pixels.
    view_bins: FacetBins,
    /// Front faces with a corner at or behind the camera plane: tried on every ray.
    straddling: Vec<u32>,
    /// Axes of the plane across the sun direction.
    sun_axes: [Vec3; 2],
    /// Each body's sun-facing faces binned in that plane.
    sun_bins: [FacetBins; 2],
}

/// At most this many cells along a side of a bin grid.
const MAX_BIN_SIDE: usize = 1024;

impl<'a> SurfaceView<'a> {
    /// The view of `bodies` (placed in the camera frame) through `camera`, lit from `sun` (unit
    /// vector towards the Sun, camera frame).
    pub fn new(camera: Camera, bodies: [PlacedBody<'a>; 2], sun: Vec3) -> Self {
        let vertices = bodies.map(|b| {
            b.mesh
                .vertices
                .par_iter()
                .map(|&v| b.rotation.apply(v) + b.position)
                .collect::<Vec<_>>()
        });
        let second_offset = bodies[0].mesh.triangles.len() as u32;
        let corners = |body: usize, tri: &[u32; 3]| tri.map(|i| vertices[body][i as usize]);
        let facets = || {
            (0..2).flat_map(move |body| {
                let offset = if body == 0 { 0 } else { second_offset };
                bodies[body]
                    .mesh
                    .triangles
                    .iter()
                    .enumerate()
                    .map(move |(k, t)| (offset + k as u32, corners(body, t)))
            })
        };
        let mut view_boxes = Vec::new();
        let mut straddling = Vec::new();
        for (id, [a, b, c]) in facets() {
            // Facing the camera at the origin.
            if (b - a).cross(c - a).dot(a) >= 0.0 {
                continue;
            }
            let in_front = [a, b, c].map(|p| p.z > 0.0);
            if in_front.iter().all(|&f| f) {
                let px = [a, b, c].map(|p| camera.project(p).expect("in front"));
                let (xs, ys) = (px.map(|p| p[0]), px.map(|p| p[1]));
                view_boxes.push((
                    id,
                    [
                        xs.into_iter().fold(f64::INFINITY, f64::min),
                        ys.into_iter().fold(f64::INFINITY, f64::min),
                        xs.into_iter().fold(f64::NEG_INFINITY, f64::max),
                        ys.into_iter().fold(f64::NEG_INFINITY, f64::max),
                    ],
                ));
            } else if in_front.iter().any(|&f| f) {
                straddling.push(id);
            }
        }
        let (lo, hi) = camera.undistorted_bounds();
        let view_bins = FacetBins::new(&view_boxes, lo, hi, MAX_BIN_SIDE);
        let helper = if sun.x.abs() < 0.9 {
            Vec3::new(1.0, 0.0, 0.0)
        } else {
            Vec3::new(0.0, 1.0, 0.0)
        };
        let e1 = sun.cross(helper).normalized().unwrap_or(helper);
        let sun_axes = [e1, sun.cross(e1)];
        let across = |p: Vec3| [p.dot(sun_axes[0]), p.dot(sun_axes[1])];
        // One grid per body, over its own extent: the bodies may be far apart.
        let sun_bins = [0, 1].map(|body| {
            let sun_boxes: Vec<(u32, [f64; 4])> = facets()
                .filter(|&(id, [a, b, c])| {
                    (id >= second_offset) == (body == 1) && (b - a).cross(c - a).dot(sun) > 0.0
                })
                .map(|(id, corners)| {
                    let q = corners.map(across);
                    let (xs, ys) = (q.map(|p| p[0]), q.map(|p| p[1]));
                    (
                        id,
                        [
                            xs.into_iter().fold(f64::INFINITY, f64::min),
                            ys.into_iter().fold(f64::INFINITY, f64::min),
                            xs.into_iter().fold(f64::NEG_INFINITY, f64::max),
                            ys.into_iter().fold(f64::NEG_INFINITY, f64::max),
                        ],
                    )
                })
                .collect();
            let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
            for (_, b) in &sun_boxes {
                lo = [lo[0].min(b[0]), lo[1].min(b[1])];
                hi = [hi[0].max(b[2]), hi[1].max(b[3])];
            }
            FacetBins::new(&sun_boxes, lo, hi, MAX_BIN_SIDE)
        });
        Self {
            camera,
            bodies,
            vertices,
            second_offset,
            sun,
            view_bins,
            straddling,
            sun_axes,
            sun_bins,
        }
    }

    /// The camera this view is seen through.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// (body, facet) of a global facet id.
    fn locate_facet(&self, id: u32) -> (usize, usize) {
        if id < self.second_offset {
            (0, id as usize)
        } else {
            (1, (id - self.second_offset) as usize)
        }
    }

    fn corners(&self, body: usize, facet: usize) -> [Vec3; 3] {
        self.bodies[body].mesh.triangles[facet].map(|i| self.vertices[body][i as usize])
    }

    /// The nearest front face along `dir` from the camera (distance in units of `dir`).
    fn cast(&self, dir: Vec3, pixel: [f64; 2]) -> Option<(u32, f64)> {
        let mut best: Option<(u32, f64)> = None;
        for &id in self.view_bins.at(pixel).iter().chain(&self.straddling) {
            let (body, facet) = self.locate_facet(id);
            if let Some(t) = ray_triangle(Vec3::default(), dir, self.corners(body, facet))
                && t > 0.0
                && best.is_none_or(|(_, b)| t < b)
            {
                best = Some((id, t));
            }
        }
        best
    }

    /// The surface point seen at pixel `pixel` of the raw (distorted) image, if a body is there.
    pub fn point_at(&self, pixel: [f64; 2]) -> Option<SurfacePoint> {
        let u = self.camera.undistort_px(pixel);
        let dir = Vec3::new(
            (u[0] - self.camera.cx) / self.camera.focal_px,
            (u[1] - self.camera.cy) / self.camera.focal_px,
            1.0,
        );
        let (id, t) = self.cast(dir, u)?;
        let (body, facet) = self.locate_facet(id);
        let b = &self.bodies[body];
        Some(SurfacePoint {
            body,
            position: b.rotation.transpose().apply(dir.scale(t) - b.position),
            facet,
        })
    }

    /// Where `point` is in this frame's camera frame, m.
    pub fn camera_frame(&self, point: &SurfacePoint) -> Vec3 {
        let b = &self.bodies[point.body];
        b.rotation.apply(point.position) + b.position
    }

    /// Whether `point` is lit: the Sun above its facet, and above its shading normal (the
    /// vertex normals interpolated, as the renderer shades), and no facet on the way to it.
    pub fn is_lit(&self, point: &SurfacePoint) -> bool {
        let p = self.camera_frame(point);
        let corners @ [a, b, c] = self.corners(point.body, point.facet);
        let Some(normal) = (b - a).cross(c - a).normalized() else {
            return false;
        };
        if normal.dot(self.sun) <= 0.0 {
            return false;
        }
        // Barycentric weights of the point, for the shading normal.
        let twice_area = (b - a).cross(c - a).norm();
        let weight = |q: Vec3, r: Vec3| (q - p).cross(r - p).norm() / twice_area;
        let (w0, w1) = (weight(b, c), weight(c, a));
        let body = &self.bodies[point.body];
        let [n0, n1, n2] = body.mesh.triangles[point.facet]
            .map(|i| body.rotation.apply(body.mesh.normals[i as usize]));
        let shading = n0.scale(w0) + n1.scale(w1) + n2.scale(1.0 - w0 - w1);
        if shading.dot(self.sun) <= 0.0 {
            return false;
        }
        // Off the surface by a hair along the normal, so the ray does not meet its own facet.
        let scale = corners.iter().map(|v| v.norm()).fold(0.0, f64::max);
        let origin = p + normal.scale(1e-9 * scale + 1e-6);
        let cell = [origin.dot(self.sun_axes[0]), origin.dot(self.sun_axes[1])];
        !self
            .sun_bins
            .iter()
            .flat_map(|bins| bins.at(cell))
            .any(|&id| {
                let (body, facet) = self.locate_facet(id);
                ray_triangle(origin, self.sun, self.corners(body, facet)).is_some_and(|t| t > 0.0)
            })
    }

    /// Where `point` appears on this frame's raw image (px), or why it is not seen there.
    pub fn locate(&self, point: &SurfacePoint) -> Result<[f64; 2], NoMotionTruth> {
        let p = self.camera_frame(point);
        let u = self.camera.project(p).ok_or(NoMotionTruth::OutsideSecond)?;
        let d = self.camera.distort_px(u);
        let (w, h) = (self.camera.width as f64, self.camera.height as f64);
        if !(d[0] >= -0.5 && d[1] >= -0.5 && d[0] <= w - 0.5 && d[1] <= h - 0.5) {
            return Err(NoMotionTruth::OutsideSecond);
        }
        // The ray through the point, parametrised by depth: the point itself is at p.z.
        let dir = p.scale(1.0 / p.z);
        match self.cast(dir, u) {
            Some((_, depth)) if depth >= p.z * (1.0 - 1e-7) => {}
            _ => return Err(NoMotionTruth::OccludedInSecond),
        }
        if !self.is_lit(point) {
            return Err(NoMotionTruth::UnlitInSecond);
        }
        Ok(d)
    }
}

/// Where the surface point seen at pixel `pixel` of `first`'s raw image appears on `second`'s
/// (px), or why there is no usable truth there (see the module documentation).
pub fn true_position(
    first: &SurfaceView,
    second: &SurfaceView,
    pixel: [f64; 2],
) -> Result<[f64; 2], NoMotionTruth> {
    let (w, h) = (first.camera.width as f64, first.camera.height as f64);
    if !(pixel[0] >= -0.5 && pixel[1] >= -0.5 && pixel[0] <= w - 0.5 && pixel[1] <= h - 0.5) {
        return Err(NoMotionTruth::Sky);
    }
    let point = first.point_at(pixel).ok_or(NoMotionTruth::Sky)?;
    if !first.is_lit(&point) {
        return Err(NoMotionTruth::UnlitInFirst);
    }
    second.locate(&point)
}

/// The Middlebury format's header tag (the bytes "PIEH").
const FLO_TAG: f32 = 202_021.25;
/// The Middlebury format's unknown-flow value (readers take anything above 1e9 as unknown).
pub const UNKNOWN_FLOW: f32 = 1e10;

/// The true motion of every pixel of a frame into the next: `flow[y * width + x]` is the
/// displacement (u, v) px of pixel (x, y), [`UNKNOWN_FLOW`] in both where there is no usable
/// truth.
#[derive(Debug, Clone, PartialEq)]
pub struct FlowMap {
    pub width: usize,
    pub height: usize,
    pub flow: Vec<[f32; 2]>,
}

impl FlowMap {
    /// The motion of every pixel of `first` into `second` (parallel over rows).
    pub fn between(first: &SurfaceView, second: &SurfaceView) -> Self {
        let (width, height) = (first.camera.width, first.camera.height);
        let flow = (0..height)
            .into_par_iter()
            .flat_map_iter(|y| {
                (0..width).map(move |x| {
                    let p = [x as f64, y as f64];
                    match true_position(first, second, p) {
                        Ok(q) => [(q[0] - p[0]) as f32, (q[1] - p[1]) as f32],
                        Err(_) => [UNKNOWN_FLOW; 2],
                    }
                })
            })
            .collect();
        Self {
            width,
            height,
            flow,
        }
    }

    /// The displacement of pixel (x, y), None where unknown or outside.
    pub fn at(&self, x: usize, y: usize) -> Option<[f32; 2]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let f = self.flow[y * self.width + x];
        (f[0].abs() < 1e9 && f[1].abs() < 1e9).then_some(f)
    }

    /// The map in the Middlebury `.flo` format.
    pub fn to_flo(&self) -> Vec<u8> {
        let mut bytes = Vec::with_capacity(12 + 8 * self.flow.len());
        bytes.extend_from_slice(&FLO_TAG.to_le_bytes());
        bytes.extend_from_slice(&(self.width as i32).to_le_bytes());
        bytes.extend_from_slice(&(self.height as i32).to_le_bytes());
        for f in &self.flow {
            bytes.extend_from_slice(&f[0].to_le_bytes());
            bytes.extend_from_slice(&f[1].to_le_bytes());
        }
        bytes
    }

    /// Reads a Middlebury `.flo` file's bytes.
    pub fn from_flo(bytes: &[u8]) -> Result<Self, String> {
        let word = |k: usize| -> Result<[u8; 4], String> {
            bytes
                .get(4 * k..4 * k + 4)
                .map(|b| b.try_into().expect("four bytes"))
                .ok_or_else(|| "truncated .flo file".to_string())
        };
        if f32::from_le_bytes(word(0)?) != FLO_TAG {
            return Err("not a .flo file (no PIEH tag)".into());
        }
        let side = |k| {
            let v = i32::from_le_bytes(word(k)?);
            usize::try_from(v)
                .ok()
                .filter(|&v| (1..=1 << 15).contains(&v))
                .ok_or_else(|| format!("bad .flo size {v}"))
        };
        let (width, height) = (side(1)?, side(2)?);
        if bytes.len() != 12 + 8 * width * height {
            return Err(format!(
                ".flo file of {} bytes for {width} x {height} pixels",
                bytes.len()
            ));
        }
        let flow = bytes[12..]
            .chunks_exact(8)
            .map(|c| {
                [
                    f32::from_le_bytes(c[..4].try_into().expect("four bytes")),
                    f32::from_le_bytes(c[4..].try_into().expect("four bytes")),
                ]
            })
            .collect();
        Ok(Self {
            width,
            height,
            flow,
        })
    }
}
