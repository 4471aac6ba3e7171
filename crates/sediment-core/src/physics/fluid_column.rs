//! The fluid column of the optional two-way coupling (fluid feedback): the profile u_f(y)
//! that follows from the fluid's share of the driving stress once the grains have taken
//! theirs, and the time average of what they take.
//!
//! Owns three things, all pure data and arithmetic:
//! - [`FeedbackParams`], the coupling's resolved constants (ρ_f, ν_f, T_f, Δy);
//! - [`ColumnStress`], the fluid's memory: per height cell, the exponential moving average
//!   over T_f of the horizontal drag force per unit box width on the grains whose centres lie
//!   in the cell, and the fluid's own momentum ledger. It is part of the simulation state
//!   (checkpoints hold it);
//! - [`FluidColumn`], the grid from y0 to h and the profile table computed from a
//!   [`ColumnStress`]: a function of it, so it is rebuilt on restore, never stored.
//!
//! The model (docs/model.md, *Fluid feedback*): the fluid is driven by a total shear stress
//! τ(y) (log: ρ_f u*², constant; parabolic: ρ_f ν_f u* (h − y), the laminar channel's). The
//! grains above y take τ_g(y); the fluid carries τ_f = τ − τ_g, kept within [0, τ]. The
//! log profile's mixing length κy gives du_f/dy = √(τ_f/ρ_f)/(κy), the laminar one
//! du_f/dy = τ_f/(ρ_f ν_f), both with u_f(y0) = 0. On the grid τ_g is constant within a
//! cell (the grains above the cell plus half of those in it), and each cell's increment of
//! u_f is the exact integral of its equation, also between nodes: with τ_g = 0 the table is
//! the undisturbed [`FluidProfile`] to round-off at every height, not only at the nodes.
//!
//! It does not kick grains ([`crate::drag`]), decide which grains count or when the average
//! is updated (`simulation/mod.rs`, the kick), nor read a scenario (`simulation/params.rs`
//! resolves [`FeedbackParams`]).

use super::fluid::FluidProfile;
use serde::{Deserialize, Serialize};

/// The coupling's constants, resolved from a validated scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeedbackParams {
    /// ρ_f, the fluid's mass per unit area (grain masses per l0²): ρ_f/ρ_p times the small
    /// grain's 2-D density.
    pub fluid_density: f64,
    /// ν_f, the fluid's kinematic viscosity (l0²/t0); enters the parabolic profile only.
    pub viscosity: f64,
    /// T_f, the fluid's response time (t0): the averaging time of τ_g.
    pub dt_response: f64,
    /// Δy, the height resolution of the column (l0).
    pub dy: f64,
}

impl FeedbackParams {
    /// Number of cells of the grid from `y0` to `h` at step [`Self::dy`] (the last one
    /// shorter where Δy does not divide h − y0).
    pub fn cells(&self, y0: f64, h: f64) -> usize {
        // A step that divides the depth up to round-off makes no sliver of a last cell.
        let x = (h - y0) / self.dy;
        ((x - 1e-9 * x.max(1.0)).ceil() as usize).max(1)
    }

    /// Weight of a kick of duration `dt` in the moving average: 1 − e^(−dt/T_f), so two
    /// half kicks with the same drag weigh exactly what one full kick does.
    pub fn weight(&self, dt: f64) -> f64 {
        -(-dt / self.dt_response).exp_m1()
    }
}

/// The fluid's memory of the grains: per cell of the column, the moving average over T_f of
/// the horizontal drag force per unit box width (1/t0², grain mass 1) on the grains whose
/// centres lie in the cell, asleep or not.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ColumnStress {
    /// Per cell, bottom first: the averaged force per unit width (1/t0²).
    tau_g_cells: Vec<f64>,
    /// Horizontal momentum per the fluid's accounting handed to the grains so far:
    /// Σ over kicks of L τ_g,inst(y0) Δt (grain mass 1, l0/t0). Sleepers' held drag is
    /// included (their contacts pass it to the plate), so without sleepers it equals the
    /// momentum ledger's drag impulse to round-off.
    handed_x: f64,
    /// The sleepers' share of [`Self::handed_x`]: the held drag, which their contacts pass
    /// to the plate rather than to their own momentum. `handed_x − held_x` is what the
    /// momentum ledger books as drag.
    #[serde(default)]
    held_x: f64,
}

impl ColumnStress {
    /// The undisturbed fluid: no grain has taken anything yet.
    pub fn undisturbed(cells: usize) -> Self {
        ColumnStress {
            tau_g_cells: vec![0.0; cells],
            handed_x: 0.0,
            held_x: 0.0,
        }
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.tau_g_cells.len()
    }

    /// Per cell, bottom first, the averaged drag force per unit width on the grains in it
    /// (1/t0²).
    pub fn tau_g_cells(&self) -> &[f64] {
        &self.tau_g_cells
    }

    /// τ_g at the grid's nodes y0 … h, averaged (1/t0²): the force per unit width on the
    /// grains in every cell above the node.
    pub fn tau_g_at_nodes(&self) -> Vec<f64> {
        let n = self.tau_g_cells.len();
        let mut out = vec![0.0; n + 1];
        for k in (0..n).rev() {
            out[k] = out[k + 1] + self.tau_g_cells[k];
        }
        out
    }

    /// Horizontal momentum the fluid handed to the grains so far (l0/t0, grain mass 1).
    pub fn handed_x(&self) -> f64 {
        self.handed_x
    }

    /// The part of [`Self::handed_x`] held by sleepers (l0/t0, grain mass 1).
    pub fn held_x(&self) -> f64 {
        self.held_x
    }

    /// Folds in one kick of duration `dt` (t0): `kick_impulse` holds, per cell, the
    /// horizontal impulse the kick gave the grains in it (held drag of sleepers included),
    /// `held` the sleepers' part of its sum, `width` is the box's (l0). Moves the average
    /// towards the kick's force per unit width by [`FeedbackParams::weight`] and books the
    /// kick in [`Self::handed_x`] and [`Self::held_x`].
    pub fn fold_kick(
        &mut self,
        kick_impulse: &[f64],
        held: f64,
        dt: f64,
        width: f64,
        p: &FeedbackParams,
    ) {
        debug_assert_eq!(kick_impulse.len(), self.tau_g_cells.len());
        let w = p.weight(dt);
        let per_force = 1.0 / (dt * width);
        let mut total = 0.0;
        for (avg, &dp) in self.tau_g_cells.iter_mut().zip(kick_impulse).rev() {
            let tau = dp * per_force;
            total += tau;
            *avg += w * (tau - *avg);
        }
        self.handed_x += width * total * dt;
        self.held_x += held;
    }
}

/// The profile's per-cell shape, bottom first.
#[derive(Debug, Clone, PartialEq)]
enum Table {
    /// In cell k: u_f(y) = base_k + slope_k ln(y/y_k), slope_k = √(τ_f,k/ρ_f)/κ (l0/t0).
    Log { slope: Vec<f64> },
    /// In cell k: du_f/dy = u* max(h_k − y, 0), h_k = h − τ_g,k/(ρ_f ν_f u*) the height
    /// where the cell's τ_f would vanish (l0).
    Parabolic { surface: Vec<f64> },
}

/// The grid from y0 to h and the fed-back profile on it.
#[derive(Debug, Clone, PartialEq)]
pub struct FluidColumn {
    /// The undisturbed profile, whose driving stress the column shares with the grains.
    profile: FluidProfile,
    params: FeedbackParams,
    /// Node heights y0 = y_0 < … < y_n = h (l0).
    nodes: Vec<f64>,
    /// u_f at each cell's lower node (l0/t0).
    base: Vec<f64>,
    table: Table,
}

impl FluidColumn {
    /// The column over `profile` (surface at `h`), undisturbed.
    pub fn new(profile: FluidProfile, params: FeedbackParams, h: f64) -> Self {
        let y0 = profile.y0();
        let n = params.cells(y0, h);
        let mut nodes: Vec<f64> = (0..n).map(|k| y0 + k as f64 * params.dy).collect();
        nodes.push(h);
        let table = match profile {
            FluidProfile::Log { .. } => Table::Log {
                slope: vec![0.0; n],
            },
            FluidProfile::Parabolic { .. } => Table::Parabolic {
                surface: vec![0.0; n],
            },
        };
        let mut column = FluidColumn {
            profile,
            params,
            nodes,
            base: vec![0.0; n],
            table,
        };
        column.update(&ColumnStress::undisturbed(n));
        column
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.base.len()
    }

    /// Node heights y0 … h (l0).
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// The cell holding height `y` (> y0): clamped to the grid.
    #[inline]
    pub fn cell_of(&self, y: f64) -> usize {
        let k = ((y - self.nodes[0]) / self.params.dy).floor();
        if k <= 0.0 {
            0
        } else {
            (k as usize).min(self.base.len() - 1)
        }
    }

    /// u_f(y) (l0/t0) for y > y0 (the fluid does nothing below; see
    /// [`FluidProfile::acts_at`]).
    #[inline]
    pub fn velocity(&self, y: f64) -> f64 {
        let k = self.cell_of(y);
        self.base[k] + self.rise(k, y)
    }

    /// Increase of u_f from cell `k`'s lower node to `y` within it.
    #[inline]
    fn rise(&self, k: usize, y: f64) -> f64 {
        let yk = self.nodes[k];
        match (&self.table, self.profile) {
            (Table::Log { slope }, _) => slope[k] * (y / yk).ln(),
            (Table::Parabolic { surface }, FluidProfile::Parabolic { u_star, .. }) => {
                let hk = surface[k];
                if hk <= yk {
                    return 0.0;
                }
                let z = y.min(hk);
                u_star * (z - yk) * (hk - 0.5 * (z + yk))
            }
            (Table::Parabolic { .. }, FluidProfile::Log { .. }) => {
                unreachable!("the table follows the profile")
            }
        }
    }

    /// Recomputes the profile from the averaged stress the grains take: in each cell τ_g is
    /// the force on the grains in the cells above plus half of that on the grains in it,
    /// never below 0 (so τ_f ≤ τ: grains faster than the fluid do not speed it beyond the
    /// undisturbed profile), and τ_f = max(τ − τ_g, 0).
    pub fn update(&mut self, stress: &ColumnStress) {
        let n = self.base.len();
        debug_assert_eq!(stress.cells(), n);
        let rho_f = self.params.fluid_density;
        let mut above = 0.0;
        let cells = stress.tau_g_cells();
        match (&mut self.table, self.profile) {
            (Table::Log { slope }, FluidProfile::Log { u_star, kappa, .. }) => {
                let tau = rho_f * u_star * u_star;
                for k in (0..n).rev() {
                    let tau_g = (above + 0.5 * cells[k]).max(0.0);
                    above += cells[k];
                    // u* √(τ_f/τ): exactly u* where the grains take nothing.
                    let share = if tau > 0.0 {
                        (1.0 - tau_g / tau).max(0.0)
                    } else {
                        0.0
                    };
                    slope[k] = u_star / kappa * share.sqrt();
                }
            }
            (Table::Parabolic { surface }, FluidProfile::Parabolic { u_star, h, .. }) => {
                let mu_u = rho_f * self.params.viscosity * u_star;
                for k in (0..n).rev() {
                    let tau_g = (above + 0.5 * cells[k]).max(0.0);
                    above += cells[k];
                    surface[k] = if mu_u > 0.0 { h - tau_g / mu_u } else { h };
                }
            }
            _ => unreachable!("the table follows the profile"),
        }
        for k in 1..n {
            self.base[k] = self.base[k - 1] + self.rise(k - 1, self.nodes[k]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: FeedbackParams = FeedbackParams {
        fluid_density: 0.8557,
        viscosity: 0.1,
        dt_response: 1.0,
        dy: 0.05,
    };

    fn profiles() -> [FluidProfile; 2] {
        [
            FluidProfile::Log {
                u_star: 10.0,
                y0: 0.5,
                kappa: 0.4,
            },
            FluidProfile::Parabolic {
                u_star: 1.5,
                y0: 0.5,
                h: 16.0,
            },
        ]
    }

    /// Heights across the column: the nodes and points between them.
    fn heights() -> impl Iterator<Item = f64> {
        (1..=3100).map(|i| 0.5 + 15.5 * i as f64 / 3100.0 - 1e-3 * (i % 7) as f64)
    }

    #[test]
    fn an_undisturbed_column_is_the_fixed_profile_to_round_off_between_nodes_too() {
        for profile in profiles() {
            for dy in [0.05, 0.3, 15.5, 0.07] {
                let c = FluidColumn::new(profile, FeedbackParams { dy, ..P }, 16.0);
                for y in heights() {
                    let (got, want) = (c.velocity(y), profile.velocity(y));
                    assert!(
                        (got - want).abs() <= 1e-13 * want.abs().max(1.0),
                        "{profile:?} dy {dy} y {y}: {got} against {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_grid_ends_at_the_surface_with_a_shorter_last_cell() {
        let c = FluidColumn::new(profiles()[0], FeedbackParams { dy: 0.07, ..P }, 16.0);
        assert_eq!(c.cells(), 222);
        assert_eq!(*c.nodes().last().unwrap(), 16.0);
        assert_eq!(c.cell_of(16.0), 221);
        assert_eq!(c.cell_of(0.5 + 1e-12), 0);
    }

    #[test]
    fn grains_slow_the_fluid_below_them_and_leave_it_monotone_and_below_the_fixed_profile() {
        for profile in profiles() {
            let mut c = FluidColumn::new(profile, P, 16.0);
            let mut stress = ColumnStress::undisturbed(c.cells());
            // A layer of drag at y ≈ 2 strong enough to stop the fluid below it, and a
            // negative one higher up (grains faster than the fluid).
            let mut impulse = vec![0.0; c.cells()];
            impulse[c.cell_of(2.0)] = 500.0;
            impulse[c.cell_of(8.0)] = -50.0;
            for _ in 0..2000 {
                stress.fold_kick(&impulse, 0.0, 0.01, 32.0, &P);
                c.update(&stress);
            }
            let mut last = 0.0;
            for y in heights() {
                let (u, fixed) = (c.velocity(y), profile.velocity(y));
                assert!(u >= last && u <= fixed * (1.0 + 1e-13), "{profile:?} {y}");
                last = u;
            }
            assert_eq!(c.velocity(1.5), 0.0, "{profile:?}");
            assert!(c.velocity(12.0) < profile.velocity(12.0), "{profile:?}");
        }
    }

    #[test]
    fn the_average_relaxes_exponentially_and_half_kicks_compose() {
        let mut full = ColumnStress::undisturbed(3);
        let mut halves = ColumnStress::undisturbed(3);
        let impulse = [0.32, 0.0, -0.032];
        full.fold_kick(&impulse, 0.0, 0.01, 32.0, &P);
        let half = impulse.map(|p| 0.5 * p);
        halves.fold_kick(&half, 0.0, 0.005, 32.0, &P);
        halves.fold_kick(&half, 0.0, 0.005, 32.0, &P);
        let w = 1.0 - (-0.01f64).exp();
        for (a, b) in full.tau_g_cells().iter().zip(halves.tau_g_cells()) {
            assert!((a - b).abs() < 1e-15);
        }
        assert!((full.tau_g_cells()[0] - w * 1.0).abs() < 1e-15);
        assert!((full.handed_x() - 0.288).abs() < 1e-15);
        assert!((halves.handed_x() - 0.288).abs() < 1e-15);
        assert_eq!(full.tau_g_at_nodes()[3], 0.0);
    }
}
