//! The bodies of a frame told apart before CLAMB measures one of them (the improved chain).
//!
//! Dimorphos apart from Didymos, or beside its limb without touching it, otherwise enters every
//! stage that follows: the lit area (the coarse radius), the correlation, the limb points and the
//! cusps. Here the lit pixels of the working image are counted per square cell, the lit cells
//! grouped into 8-connected components, the target's component chosen (Didymos: the one with the
//! most lit pixels; Dimorphos: the second, when there are two or more), and every other
//! component that is a body (at least a cell's worth of lit pixels and 1 % of the target's:
//! Dimorphos' lit area is about 4 % of Didymos' at equal phase) set to zero, below any
//! threshold, so that no later stage sees it.
//!
//! A component cut by the image border is blanked too, whatever its size, unless the target's own
//! component reaches the border: a sliver of Dimorphos at the edge is no island of Didymos, and
//! left in place it would make the target look cut by the border.
//!
//! Bodies whose lit cells touch are one component and are left as they are: a transit or an
//! occultation is not separated here. A cell is `CELL` working pixels wide, so two bodies closer
//! than about a cell count as touching. Smaller components are left in place: islands of the
//! target's own surface lit beyond its terminator belong to its lit area (blanking them too
//! biased the lit-area radius of the chain without the pole by a further 2 px on the 1000-frame
//! fly-by), and isolated specks weigh nothing.

use crate::Target;

/// Cell side, working pixels.
const CELL: usize = 4;

/// No parent: a root of the union-find forest.
const ROOT: u32 = u32::MAX;

/// What [`BodySeparator::keep_target`] did to a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Separation {
    /// Lit components found (0 for a frame without lit pixels).
    pub components: usize,
    /// Lit working pixels set to zero because they belong to another body.
    pub masked_pixels: u32,
    /// Lit pixels of the target's component.
    pub kept_pixels: u32,
}

/// Whether a component of `pixels` lit pixels beside a target of `target_pixels` is a body.
fn is_body(pixels: u32, target_pixels: u32) -> bool {
    pixels >= (CELL * CELL) as u32 && u64::from(pixels) * 100 >= u64::from(target_pixels)
}

/// The cell grid and its union-find forest, planned once for a working-image size (no
/// allocation per frame).
#[derive(Debug, Clone)]
pub struct BodySeparator {
    width: usize,
    height: usize,
    grid_width: usize,
    grid_height: usize,
    /// Lit pixels per cell.
    lit: Vec<u32>,
    /// Union-find parent of each lit cell ([`ROOT`] for a root).
    parent: Vec<u32>,
    /// Lit pixels of the component whose root is the cell (0 elsewhere).
    sums: Vec<u32>,
    /// Whether the component whose root is the cell has a cell on the grid's border.
    at_border: Vec<bool>,
}

impl BodySeparator {
    /// A separator for `width` x `height` working images.
    pub fn new(width: usize, height: usize) -> Self {
        let (grid_width, grid_height) = (width.div_ceil(CELL), height.div_ceil(CELL));
        Self {
            width,
            height,
            grid_width,
            grid_height,
            lit: vec![0; grid_width * grid_height],
            parent: vec![ROOT; grid_width * grid_height],
            sums: vec![0; grid_width * grid_height],
            at_border: vec![false; grid_width * grid_height],
        }
    }

    /// Sets to zero every pixel of `work` (row-major, the planned size) in the cells of the lit
    /// components other than `target`'s; a pixel is lit above `threshold`.
    pub fn keep_target(&mut self, work: &mut [f32], threshold: f32, target: Target) -> Separation {
        debug_assert_eq!(work.len(), self.width * self.height);
        self.count_lit(work, threshold);
        self.join_neighbours();
        self.sum_components();
        let Some((keep, components)) = self.target_root(target) else {
            return Separation::default();
        };
        let kept_pixels = self.sums[keep as usize];
        let target_at_border = self.at_border[keep as usize];
        let mut masked_pixels = 0;
        for cell in 0..self.lit.len() {
            if self.lit[cell] == 0 {
                continue;
            }
            let root = self.find(cell) as usize;
            let cut_sliver = self.at_border[root] && !target_at_border;
            if root == keep as usize || !(is_body(self.sums[root], kept_pixels) || cut_sliver) {
                continue;
            }
            masked_pixels += self.lit[cell];
            let (gx, gy) = (cell % self.grid_width, cell / self.grid_width);
            let x_end = ((gx + 1) * CELL).min(self.width);
            for y in gy * CELL..((gy + 1) * CELL).min(self.height) {
                work[y * self.width + gx * CELL..y * self.width + x_end].fill(0.0);
            }
        }
        Separation {
            components,
            masked_pixels,
            kept_pixels,
        }
    }

    /// Each component's lit pixels, and whether it reaches the grid's border, at its root.
    fn sum_components(&mut self) {
        self.sums.fill(0);
        self.at_border.fill(false);
        let (gw, gh) = (self.grid_width, self.grid_height);
        for cell in 0..self.lit.len() {
            if self.lit[cell] != 0 {
                let root = self.find(cell) as usize;
                self.sums[root] += self.lit[cell];
                let (gx, gy) = (cell % gw, cell / gw);
                self.at_border[root] |= gx == 0 || gy == 0 || gx + 1 == gw || gy + 1 == gh;
            }
        }
    }

    fn count_lit(&mut self, work: &[f32], threshold: f32) {
        self.lit.fill(0);
        self.parent.fill(ROOT);
        for (y, row) in work.chunks_exact(self.width).enumerate() {
            let cells = &mut self.lit[(y / CELL) * self.grid_width..][..self.grid_width];
            for (cell, pixels) in cells.iter_mut().zip(row.chunks(CELL)) {
                *cell += pixels
                    .iter()
                    .map(|&v| u32::from(v > threshold))
                    .sum::<u32>();
            }
        }
    }

    /// Joins every lit cell with its lit neighbours to the left, above-left, above and
    /// above-right (together, the 8-neighbourhood).
    fn join_neighbours(&mut self) {
        let gw = self.grid_width;
        for gy in 0..self.grid_height {
            for gx in 0..gw {
                let cell = gy * gw + gx;
                if self.lit[cell] == 0 {
                    continue;
                }
                let mut join = |other: usize| {
                    if self.lit[other] != 0 {
                        self.union(cell, other);
                    }
                };
                if gx > 0 {
                    join(cell - 1);
                }
                if gy > 0 {
                    let above = cell - gw;
                    join(above);
                    if gx > 0 {
                        join(above - 1);
                    }
                    if gx + 1 < gw {
                        join(above + 1);
                    }
                }
            }
        }
    }

    fn find(&mut self, mut cell: usize) -> u32 {
        while self.parent[cell] != ROOT {
            let parent = self.parent[cell] as usize;
            // Path halving: point at the grandparent on the way up.
            if self.parent[parent] != ROOT {
                self.parent[cell] = self.parent[parent];
            }
            cell = parent;
        }
        cell as u32
    }

    fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            // The smaller index is the root, so that a component's root is its first cell.
            let (root, child) = (ra.min(rb), ra.max(rb));
            self.parent[child as usize] = root;
        }
    }

    /// The root of the target's component and the number of components; `None` without lit
    /// cells. Didymos is the component with the most lit pixels, Dimorphos the one with the
    /// second most (the only one when there is one).
    fn target_root(&self, target: Target) -> Option<(u32, usize)> {
        // The two largest components (root, pixels), largest first.
        let mut largest: [Option<(u32, u32)>; 2] = [None; 2];
        let mut components = 0;
        for (root, &pixels) in self.sums.iter().enumerate() {
            if pixels == 0 {
                continue;
            }
            components += 1;
            let entry = Some((root as u32, pixels));
            if largest[0].is_none_or(|(_, p)| pixels > p) {
                largest = [entry, largest[0]];
            } else if largest[1].is_none_or(|(_, p)| pixels > p) {
                largest[1] = entry;
            }
        }
        let chosen = match target {
            Target::Didymos => largest[0],
            Target::Dimorphos => largest[1].or(largest[0]),
        };
        chosen.map(|(root, _)| (root, components))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 64 x 48 working image with discs of (centre, radius) at 100 DN on a 0 DN sky.
    fn discs(discs: &[((f64, f64), f64)]) -> Vec<f32> {
        let (w, h) = (64, 48);
        let mut work = vec![0.0f32; w * h];
        for y in 0..h {
            for x in 0..w {
                if discs
                    .iter()
                    .any(|&((cx, cy), r)| (x as f64 - cx).hypot(y as f64 - cy) <= r)
                {
                    work[y * w + x] = 100.0;
                }
            }
        }
        work
    }

    fn lit(work: &[f32]) -> usize {
        work.iter().filter(|&&v| v > 50.0).count()
    }

    #[test]
    fn the_other_body_is_blanked_and_the_target_kept_whole() {
        let big = ((20.0, 24.0), 12.0);
        let small = ((52.0, 10.0), 4.0);
        let alone_big = lit(&discs(&[big]));
        let alone_small = lit(&discs(&[small]));
        let mut separator = BodySeparator::new(64, 48);

        let mut work = discs(&[big, small]);
        let s = separator.keep_target(&mut work, 50.0, Target::Didymos);
        assert_eq!(s.components, 2);
        assert_eq!(s.masked_pixels as usize, alone_small);
        assert_eq!(s.kept_pixels as usize, alone_big);
        assert_eq!(work, discs(&[big]));

        let mut work = discs(&[big, small]);
        let s = separator.keep_target(&mut work, 50.0, Target::Dimorphos);
        assert_eq!(s.masked_pixels as usize, alone_big);
        assert_eq!(work, discs(&[small]));
    }

    #[test]
    fn touching_bodies_and_a_single_body_are_left_alone() {
        let mut separator = BodySeparator::new(64, 48);
        // Discs 1 px apart fall into neighbouring cells: one component.
        let touching = [((20.0, 24.0), 12.0), ((37.0, 24.0), 4.0)];
        for target in [Target::Didymos, Target::Dimorphos] {
            let mut work = discs(&touching);
            let s = separator.keep_target(&mut work, 50.0, target);
            assert_eq!((s.components, s.masked_pixels), (1, 0));
            assert_eq!(work, discs(&touching));
        }
        let mut blank = vec![0.0f32; 64 * 48];
        assert_eq!(
            separator.keep_target(&mut blank, 50.0, Target::Didymos),
            Separation::default()
        );
    }

    #[test]
    fn specks_stay_a_small_body_goes_and_a_ragged_edge_image_keeps_its_size() {
        // A 61 x 45 image (cells cut at the right and bottom edges) with a body and two specks.
        let (w, h) = (61, 45);
        let mut work = vec![0.0f32; w * h];
        for y in 10..30 {
            for x in 10..40 {
                work[y * w + x] = 100.0;
            }
        }
        work[44 * w + 60] = 100.0;
        work[6 * w + 55] = 100.0;
        let mut separator = BodySeparator::new(w, h);
        let mut before = work.clone();
        let s = separator.keep_target(&mut work, 50.0, Target::Didymos);
        // The speck in the corner is cut by the border while the target is not: it goes.
        before[44 * w + 60] = 0.0;
        assert_eq!((s.components, s.masked_pixels, s.kept_pixels), (3, 1, 600));
        assert_eq!(work, before, "an inner speck is not a body");
        // A 4 x 4 block (16 px, 2.7 % of the body) apart from it is one.
        for y in 36..40 {
            for x in 48..52 {
                work[y * w + x] = 100.0;
            }
        }
        let s = separator.keep_target(&mut work, 50.0, Target::Didymos);
        assert_eq!((s.components, s.masked_pixels), (3, 16));
        assert_eq!(work, before);
    }

    #[test]
    fn a_sliver_at_the_border_goes_unless_the_target_reaches_the_border_too() {
        let sliver = ((66.0, 40.0), 3.0);
        let mut separator = BodySeparator::new(64, 48);
        let mut work = discs(&[((24.0, 24.0), 12.0), sliver]);
        let s = separator.keep_target(&mut work, 50.0, Target::Didymos);
        assert!(s.masked_pixels > 0 && s.masked_pixels < 16, "{s:?}");
        assert_eq!(work, discs(&[((24.0, 24.0), 12.0)]));
        // A target cut by the left border keeps what lies at the right one: it may be its own.
        let cut = [((4.0, 24.0), 12.0), sliver];
        let mut work = discs(&cut);
        let s = separator.keep_target(&mut work, 50.0, Target::Didymos);
        assert_eq!(s.masked_pixels, 0);
        assert_eq!(work, discs(&cut));
    }
}
