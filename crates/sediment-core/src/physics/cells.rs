//! Cell list over the box: periodic in x, bounded in y.
//!
//! Owns which grain sits in which cell (tracked as an integer, changed only by cell-crossing
//! events or a rebuild, never re-derived from a rounded position mid-interval) and the
//! 3 × 3 neighbourhood walk. Cells are at least one largest diameter wide, so any pair in
//! contact is in neighbouring cells. It does not predict crossings (see [`crate::simulation`]).

use crate::physics::event_queue::Face;
use crate::physics::grain::{GrainId, GrainSet};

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
    /// Column and row of each grain: read about four times per prediction, and stored
    /// rather than derived from a cell index so that reading them costs no division.
    place: Vec<(u32, u32)>,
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
            place: vec![(0, 0); n],
        }
    }

    /// Puts every grain in the cell its position says (used at sync points only).
    pub fn rebuild(&mut self, grains: &GrainSet) {
        self.head.fill(NIL);
        for (i, g) in grains.grains.iter().enumerate() {
            let col = ((g.x / self.cw).floor().max(0.0) as usize).min(self.ncx - 1);
            let row = ((g.y / self.ch).floor().max(0.0) as usize).min(self.ncy - 1);
            self.insert(i, col, row);
        }
    }

    /// Column and row of grain `i`.
    #[inline]
    pub fn col_row(&self, i: GrainId) -> (usize, usize) {
        let (col, row) = self.place[i];
        (col as usize, row as usize)
    }

    /// Moves grain `i` to the cell at (`col`, `row`).
    pub fn move_to(&mut self, i: GrainId, col: usize, row: usize) {
        self.remove(i);
        self.insert(i, col, row);
    }

    fn insert(&mut self, i: GrainId, col: usize, row: usize) {
        let c = row * self.ncx + col;
        let h = self.head[c];
        self.next[i] = h;
        self.prev[i] = NIL;
        if h != NIL {
            self.prev[h as usize] = i as u32;
        }
        self.head[c] = i as u32;
        self.place[i] = (col as u32, row as u32);
    }

    fn remove(&mut self, i: GrainId) {
        let (p, n) = (self.prev[i], self.next[i]);
        if p == NIL {
            let (col, row) = self.col_row(i);
            self.head[row * self.ncx + col] = n;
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
        let (left, right) = (self.wrap_left(col), self.wrap_right(col));
        let row = row as isize;
        let heads = [
            self.head_at(row - 1, left),
            self.head_at(row - 1, col),
            self.head_at(row - 1, right),
            self.head_at(row, left),
            self.head_at(row, col),
            self.head_at(row, right),
            self.head_at(row + 1, left),
            self.head_at(row + 1, col),
            self.head_at(row + 1, right),
        ];
        self.for_each_in_lists(i, &heads, f);
    }

    /// After grain `i` crossed `face` into its current cell, calls `f` for the grains in
    /// the strip of three cells that just became neighbours (the others were seen before).
    #[inline]
    pub fn for_each_new_neighbour(&self, i: GrainId, face: Face, f: impl FnMut(GrainId)) {
        let (col, row) = self.col_row(i);
        let row = row as isize;
        let heads = match face {
            Face::Right | Face::Left => {
                let c = if face == Face::Right {
                    self.wrap_right(col)
                } else {
                    self.wrap_left(col)
                };
                [
                    self.head_at(row - 1, c),
                    self.head_at(row, c),
                    self.head_at(row + 1, c),
                ]
            }
            Face::Up | Face::Down => {
                let r = if face == Face::Up { row + 1 } else { row - 1 };
                [
                    self.head_at(r, self.wrap_left(col)),
                    self.head_at(r, col),
                    self.head_at(r, self.wrap_right(col)),
                ]
            }
        };
        self.for_each_in_lists(i, &heads, f);
    }

    #[inline]
    fn wrap_left(&self, col: usize) -> usize {
        if col == 0 {
            self.ncx - 1
        } else {
            col - 1
        }
    }

    #[inline]
    fn wrap_right(&self, col: usize) -> usize {
        if col + 1 == self.ncx {
            0
        } else {
            col + 1
        }
    }

    /// First grain of the cell at (`col`, `row`); rows outside the box hold nobody.
    #[inline]
    fn head_at(&self, row: isize, col: usize) -> u32 {
        if row < 0 || row >= self.ncy as isize {
            NIL
        } else {
            self.head[row as usize * self.ncx + col]
        }
    }

    /// Calls `f` for every grain other than `i` in the lists starting at `heads`.
    ///
    /// Most cells are empty (0.4 grains a cell in the φ = 0.3 gas), and whether the next
    /// one is was the engine's most mispredicted branch: the non-empty lists are picked
    /// from a bit mask instead, so the walk branches once per non-empty cell.
    #[inline]
    fn for_each_in_lists<const K: usize>(
        &self,
        i: GrainId,
        heads: &[u32; K],
        mut f: impl FnMut(GrainId),
    ) {
        let mut occupied: u32 = 0;
        for (k, &h) in heads.iter().enumerate() {
            occupied |= ((h != NIL) as u32) << k;
        }
        while occupied != 0 {
            let mut j = heads[occupied.trailing_zeros() as usize];
            occupied &= occupied - 1;
            while j != NIL {
                if j as usize != i {
                    f(j as usize);
                }
                j = self.next[j as usize];
            }
        }
    }
}
