//! Cell list over the box: periodic in x, bounded in y.
//!
//! Owns which grain sits in which cell (tracked as an integer, changed only by cell-crossing
//! events or a rebuild, never re-derived from a rounded position mid-interval) and the
//! 3 × 3 neighbourhood walk. Cells are at least one largest diameter wide, so any pair in
//! contact is in neighbouring cells. It does not predict crossings (see [`crate::simulation`]).

use crate::event_queue::Face;
use crate::grain::{GrainId, GrainSet};

const NIL: u32 = u32::MAX;

/// Which cells around a grain a neighbour walk covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reach {
    /// The whole 3 × 3 block.
    Block,
    /// Only the strip of three cells that came into reach by crossing this face.
    NewStrip(Face),
}

/// Grid geometry and membership lists (intrusive doubly linked lists: O(1) moves).
#[derive(Debug, Clone)]
pub struct CellList {
    /// Number of columns (≥ 3, so the periodic neighbours are distinct).
    pub ncx: usize,
    /// Number of rows (≥ 1).
    pub ncy: usize,
    /// Column width (l0).
    pub cw: f64,
    /// Row height (l0).
    pub ch: f64,
    head: Vec<u32>,
    next: Vec<u32>,
    prev: Vec<u32>,
    cell: Vec<u32>,
}

impl CellList {
    /// Grid for a box of width `l` and height `h` with cells at least `min_size` wide.
    pub fn new(l: f64, h: f64, min_size: f64, n: usize) -> Self {
        let ncx = ((l / min_size).floor() as usize).max(3);
        let ncy = ((h / min_size).floor() as usize).max(1);
        CellList {
            ncx,
            ncy,
            cw: l / ncx as f64,
            ch: h / ncy as f64,
            head: vec![NIL; ncx * ncy],
            next: vec![NIL; n],
            prev: vec![NIL; n],
            cell: vec![0; n],
        }
    }

    /// Puts every grain in the cell its position says (used at sync points only).
    pub fn rebuild(&mut self, grains: &GrainSet) {
        self.head.fill(NIL);
        for (i, g) in grains.grains.iter().enumerate() {
            let col = ((g.x / self.cw).floor().max(0.0) as usize).min(self.ncx - 1);
            let row = ((g.y / self.ch).floor().max(0.0) as usize).min(self.ncy - 1);
            self.insert(i, row * self.ncx + col);
        }
    }

    /// Column and row of grain `i`.
    #[inline]
    pub fn col_row(&self, i: GrainId) -> (usize, usize) {
        let c = self.cell[i] as usize;
        (c % self.ncx, c / self.ncx)
    }

    /// Moves grain `i` to the cell at (`col`, `row`).
    pub fn move_to(&mut self, i: GrainId, col: usize, row: usize) {
        self.remove(i);
        self.insert(i, row * self.ncx + col);
    }

    fn insert(&mut self, i: GrainId, c: usize) {
        let h = self.head[c];
        self.next[i] = h;
        self.prev[i] = NIL;
        if h != NIL {
            self.prev[h as usize] = i as u32;
        }
        self.head[c] = i as u32;
        self.cell[i] = c as u32;
    }

    fn remove(&mut self, i: GrainId) {
        let (p, n) = (self.prev[i], self.next[i]);
        if p == NIL {
            self.head[self.cell[i] as usize] = n;
        } else {
            self.next[p as usize] = n;
        }
        if n != NIL {
            self.prev[n as usize] = p;
        }
    }

    /// Calls `f` for every grain other than `i` within `reach` of `i`'s cell.
    #[inline]
    pub fn for_each_in(&self, i: GrainId, reach: Reach, f: impl FnMut(GrainId)) {
        match reach {
            Reach::Block => self.for_each_neighbour(i, f),
            Reach::NewStrip(face) => self.for_each_new_neighbour(i, face, f),
        }
    }

    /// Calls `f` for every grain other than `i` in the 3 × 3 block around `i`'s cell.
    #[inline]
    pub fn for_each_neighbour(&self, i: GrainId, f: impl FnMut(GrainId)) {
        let (col, row) = self.col_row(i);
        self.for_each_in_block(i, col, row, 1, 1, f);
    }

    /// After grain `i` crossed `face` into its current cell, calls `f` for the grains in
    /// the strip of three cells that just became neighbours (the others were seen before).
    #[inline]
    pub fn for_each_new_neighbour(&self, i: GrainId, face: Face, f: impl FnMut(GrainId)) {
        let (col, row) = self.col_row(i);
        match face {
            Face::Right => self.for_each_in_block(i, self.wrap(col as isize + 1), row, 0, 1, f),
            Face::Left => self.for_each_in_block(i, self.wrap(col as isize - 1), row, 0, 1, f),
            Face::Up if row + 1 < self.ncy => self.for_each_in_block(i, col, row + 1, 1, 0, f),
            Face::Down if row > 0 => self.for_each_in_block(i, col, row - 1, 1, 0, f),
            Face::Up | Face::Down => {}
        }
    }

    #[inline]
    fn wrap(&self, c: isize) -> usize {
        c.rem_euclid(self.ncx as isize) as usize
    }

    /// Grains other than `i` in columns col ± `dc` (periodic) and rows row ± `dr` (clamped).
    #[inline]
    fn for_each_in_block(
        &self,
        i: GrainId,
        col: usize,
        row: usize,
        dc: usize,
        dr: usize,
        mut f: impl FnMut(GrainId),
    ) {
        let r0 = row.saturating_sub(dr);
        let r1 = (row + dr).min(self.ncy - 1);
        // Columns col, then col ∓ 1 when dc = 1 (periodic), without a division per cell.
        let left = if col == 0 { self.ncx - 1 } else { col - 1 };
        let right = if col + 1 == self.ncx { 0 } else { col + 1 };
        let cols = [col, left, right];
        for r in r0..=r1 {
            for &c in &cols[..2 * dc + 1] {
                let mut j = self.head[r * self.ncx + c];
                while j != NIL {
                    if j as usize != i {
                        f(j as usize);
                    }
                    j = self.next[j as usize];
                }
            }
        }
    }
}
