//! # sediment-core: event-driven hard disks dragged by a fluid
//!
//! A 2-D bed of inelastic hard disks (docs/model.md) resting on a
//! rough plate and dragged by a prescribed fluid velocity profile. Pure computation: no
//! files, no terminal. The data flow is
//! [`Scenario`] → [`Simulation`] → [`RunOutput`] (observables, steady state, counters).
//!
//! ```
//! use sediment_core::{Scenario, Simulation, Profile};
//! let mut s = Scenario::default();            // docs/model.md's standard scene
//! s.fluid.profile = Profile::Parabolic;
//! s.fluid.u_star = 1.5;
//! s.domain.width = 8.0;                       // a small box for the example
//! s.run.t_end = 0.5;
//! let mut sim = Simulation::new(&s)?;         // validates, builds the seeded bed
//! while !sim.is_finished() {
//!     sim.step()?;                            // one drag interval
//! }
//! let out = sim.finish();
//! assert_eq!(out.flux.unwrap().q.len(), 6);   // samples at t = 0, 0.1, …, 0.5
//! # Ok::<(), sediment_core::SimError>(())
//! ```
//!
//! ## Units and parameters
//! Lengths in l0, times in t0, every grain has mass 1; g = 12 l0/t0² downwards. Every
//! parameter of docs/model.md is a field of [`Scenario`] (serde, unknown fields rejected) with
//! docs/model.md's default; [`Scenario::validate`] names the field and the allowed range of any
//! bad value. Choices docs/model.md leaves open are parameters too, listed below with the
//! reason for their default.
//!
//! ## The scheme
//! **Free flight.** Between events a grain follows its exact parabola ([`flight`]). Grains
//! are advanced only when an event touches them; each keeps its own clock.
//!
//! **Events.** Pair contacts are roots of the quadratic of the relative motion, which is a
//! straight line because both grains feel the same gravity; plate, surface and cell-row
//! crossings are roots of the flight's quadratic. Predictions follow the *stable
//! algorithm* of Bannerman et al. (Comp. Part. Mech. 2014): no root is negative, an
//! approaching pair found overlapped by round-off collides at once, a receding one is
//! ignored — so no event is ever scheduled in the past and the loop checks it.
//!
//! **Scheduling.** A cell list ([`cells`], cells ≥ one largest diameter, periodic in x)
//! limits pair predictions to the 3 × 3 neighbourhood; after a crossing only the strip that
//! came into reach is examined. Each grain has one queue entry, its earliest event, in a
//! 4-ary tournament tree ([`event_queue`]): O(1) peek, O(log N) update, ties broken by grain
//! id so the order is deterministic. Invalidation is lazy: a pair entry carries the
//! partner's event counter and is re-predicted when it reaches the top stale. A pair time
//! goes into the entry of the grain that predicted it only: the pair's next collision is
//! found by whichever of the two changed velocity last, so the earliest entry in the queue
//! is always the system's next event (checked against brute force in the tests). Nothing
//! is predicted beyond the next sync point, where the rebuild predicts every grain afresh:
//! a pair that provably cannot touch before it (or before the grain's best candidate) is
//! dropped before its square root (what that saves: docs/notes/gas-speed.md, "Where the gas's time
//! goes").
//!
//! **One event type** ([`event::Contact`]): a pair of awake grains, a flyer meeting a
//! sleeper, the plate, the top wall. The queue keeps each grain's next one in a compact
//! form beside the cell crossings (bookkeeping, not events of the model), the loop executes
//! it, an [`EventHandler`] is shown it first, and the observers record it, all in this one
//! type.
//!
//! **Contacts** ([`collision`]): every contact of the model (a pair of grains, the plate,
//! the surface, a sleeper) lives in one module with its prediction and its velocity rule
//! side by side, as DynamO's "locals" do; the event loop asks a contact when it is due and
//! applies its rule. Pairs follow docs/model.md's rule with normal restitution r and tangential
//! restitution β (β = −1: smooth). **TC model**: each grain remembers its last contact
//! (walls and sleepers included); if either grain collided less than t_c ago, the contact
//! is elastic and smooth (r = 1, β = −1) and counted in [`Counters::tc_elastic`].
//! **Walls**: the plate reverses the whole velocity, the surface only v_y.
//!
//! **Drag** ([`drag`], [`fluid`]). Drag acts as velocity kicks at a fixed interval Δt_d
//! (`drag.interval`, default 0.01 t0) on every grain whose centre is above y0 (the others are
//! not touched). Each kick integrates dv/dt = −γ(v − u_f) exactly for u_f frozen at the
//! grain's height — exponential relaxation for the linear law, |w| ← |w|/(1 + c|w|Δt) for the
//! quadratic law, the closed-form integral of its correlation for the empirical law (below)
//! — so it never overshoots u_f for any γΔt_d. Two schemes
//! (`drag.scheme`):
//! - `lie`: a full kick at the end of each interval, samples taken before it: **first order**
//!   in Δt_d;
//! - `strang` (default): half kicks either side of every interval (merged into one full
//!   kick at interior points, since the kicks are exact flows), samples taken between the
//!   two halves: **second order** in Δt_d.
//!
//! The test `tests/single_grain.rs` measures the orders on a grain relaxing to u_f
//! (observed slopes 1 and 2 within ±0.15, both laws); `tests/empirical_drag.rs` does the
//! same for the empirical law against a converged RK4 reference.
//!
//! **The empirical law** (`drag.law = "empirical"`, never chosen by `auto`): docs/model.md's
//! quadratic form with C_D taken from a correlation of the grain Reynolds number
//! Re = |u_f − v| d/ν, i.e. dv/dt = (3/4)(ρ_f/ρ_p)(C_D(Re)/d)|u_f − v|(u_f − v), with
//! `drag.density_ratio` ρ_f/ρ_p, `drag.viscosity` ν (l0²/t0) and `drag.cd_model`
//! ([`scenario::CdModelChoice`]; the formulas are [`drag::CdModel`]'s):
//! - `dallavalle` (default): C_D = (0.63 + 4.8/√Re)² (Dallavalle 1948); Stokes limit
//!   23.04/Re, C_D∞ = 0.397;
//! - `cheng`: C_D = [(32/Re)^(2/3) + 1]^(3/2) (Cheng 1997, natural sediment); 32/Re, C_D∞ = 1;
//! - `schiller_naumann`: C_D = 24/Re (1 + 0.15 Re^0.687) for Re ≤ 1000, 0.44 beyond
//!   (Schiller & Naumann 1933, spheres); exactly Stokes' 24/Re, C_D∞ = 0.44.
//!
//! Slow slip gives the linear law with γ = (3/4)K ν ρ_f/(ρ_p d²) for C_D → K/Re (γ =
//! 18 ν ρ_f/(ρ_p d²) for Stokes' K = 24), fast slip the quadratic law with
//! `cd_rho` = C_D∞ ρ_f/ρ_p. The kick is an exact flow like the other two: in y = ln Re the
//! slip obeys dy/dt = −a C_D(Re) Re with a = (3/4)(ρ_f/ρ_p)ν/d², and each correlation has a
//! closed-form Φ(y) = ∫dy/(C_D Re) (partial fractions in √Re for Dallavalle, in
//! √(k² + Re^(2/3)) for Cheng, in Re^0.687 for Schiller–Naumann); the kick solves
//! Φ(y₁) = Φ(y₀) − aΔt, explicitly for Schiller–Naumann, by Newton's method to round-off for
//! the other two (started from the exact flow of a log-linear C_D Re, which is exact in both
//! limits, so few iterations are needed). Φ is increasing and concave in y, so the
//! iteration converges monotonically from below and y₁ ≤ y₀: the slip shrinks, keeps its
//! direction and never passes u_f, for any γΔt (`tests/empirical_drag.rs` checks it against
//! RK4). The scheme orders are unchanged (Lie 1, Strang 2, for each correlation). A kick
//! costs a few logarithms and exponentials per grain instead of one division (the orders,
//! the iterations and the cost measured: `docs/drag.md`).
//!
//! *Unit mass.* docs/model.md gives every grain mass 1, but the drag laws are accelerations: the
//! empirical law, like the quadratic one, is the drag force on a sphere of diameter d and
//! density ρ_p, (1/2)ρ_f C_D (πd²/4)|w|w, divided by that sphere's mass ρ_p πd³/6. So ρ_f/ρ_p
//! is the only density that enters, the 1/d makes a large grain's drag per unit mass 5/6 of
//! a small one's at the same C_D (as for `cd_rho`), and the unit mass of the collision rule is
//! not used by the drag: the two sizes are treated as equally dense spheres for the fluid
//! and as equal masses for collisions, exactly as the quadratic law already does.
//!
//! What the law changes in q(u*) (threshold, shape, fits) and what it costs is measured in
//! `docs/drag.md`, with the defaults' settling speeds and how to use the law in a sweep.
//!
//! **Sync points.** Every Δt_d all grains are brought to the common time, the samples due
//! are taken, the kick is applied and the cell list and queue are rebuilt from the state.
//! These are the checkpoint points: [`Simulation::checkpoint`] captures the state alone
//! (grains with their clocks and TC stamps, RNG, schedule indices, observers, counters);
//! [`Simulation::restore`] rebuilds the scratch exactly as the uninterrupted run does, so
//! a resumed run is bit-identical to one that never stopped (`tests/checkpoint.rs`).
//! The last sync point of a run has no opening half kick (there is no next interval), so
//! under Strang a run ends on the state its last sample read.
//!
//! ## Starting from another run's bed ([`BedState`])
//! A fresh run builds its initial state from `grains.init` and the seed ([`bed`]).
//! [`Simulation::from_bed`] starts a run from the grains another run ended with instead
//! (continuation: the run at the next u* of a chain starts where the one before stopped).
//! [`Simulation::bed_state`], taken at the end of a run before [`Simulation::finish`],
//! holds what carries over: each grain's position, velocity and radius, and the box
//! (serde; a JSON round trip with `float_roundtrip` keeps every bit). Everything else is
//! the new run's own:
//! - **its scenario**: u*, profile, drag, observers, run length and seed are the new
//!   scenario's, and the run starts at t = 0 with its own t = 0 sample, counters and
//!   ledgers. The seed draws nothing: it only builds fresh beds, so a run from a bed is
//!   the same for every seed;
//! - **clocks**: every grain's clock restarts at t = 0, and its TC clock as never
//!   collided. A grain that collided less than t_c before the end of the old run has its
//!   next contact inelastic where the old run would have made it elastic: one contact per
//!   resting pair, within the first t_c;
//! - **sleep**: every grain starts awake, with no rest spell behind it. The next run's
//!   fluid differs, so a grain still under the old fluid may not be still under the new
//!   one: the stillness policy re-establishes sleep within one window (1 t0 by default)
//!   wherever the bed stays still;
//! - **velocities are kept exactly**. The old run ended on its closing half kick (Lie:
//!   its full kick), and the new run opens with its own half kick (Lie: none), so the
//!   junction is one ordinary step whose two halves use the old and the new fluid: at the
//!   same u*, the grains after the new run's opening kick are bit for bit those of a run
//!   that never stopped (`tests/from_bed.rs`).
//!
//! The bed must fit the scenario ([`BedState::check_fits`], [`SimError::Bed`] naming the
//! mismatch): the same box, the grain count and sizes a fresh state of its `grains`
//! section has (in any order), every grain finite and inside the box, no overlap beyond
//! round-off ([`BED_MAX_OVERLAP`], the stress suite's 10⁻⁹ of a contact distance). The
//! same scenario and bed give the same run bit for bit.
//!
//! ## Sleeping grains: the quiescent-bed shortcut (`sleep`, off in the model)
//! A bed at rest costs events at rates near 1/t_c per contact and carries no flux. The
//! shortcut is one policy and one wake rule ([`scenario::Sleep`]): `sleep.policy` is
//! `"off"` (the default scenario's, the converged model's) or `{"stillness": {…}}`
//! ([`scenario::Stillness`]); `sleep.wake` ([`scenario::WakeRule`]) says what wakes a
//! sleeper. Which preset turns it on is in *Numerics presets* below.
//!
//! **Falling asleep (stillness).** At rest means still rather than slow. At each sync
//! point a grain counts one more sync point at rest while it lies within `displacement`
//! (0.01 l0) of where its rest spell began, and after `window` of them (100: 1 t0 at
//! Δt_d = 0.01) it **falls asleep** if it touches (gap < `contact_gap`) the plate or a
//! sleeper, nothing awake touches it from below, and every awake grain it touches has
//! itself been at rest for a whole window (*amid stillness*). Grains fall asleep from the
//! plate up within a sync point, so a still cluster freezes at once. A sleeper has v = 0,
//! no gravity, no drag kick, no queue entry; to the others it is an immovable disk: the
//! contact time of a parabola with a fixed disk is the first fall to zero of a quartic,
//! solved by conservative advancement ([`roots::Poly::first_fall_to_zero`],
//! [`flight::static_contact_time`]) up to the next sync point (the rebuild there predicts
//! everything afresh). A creeping grain, however slow, leaves its spot and stays awake
//! (`tests/sleep.rs`). What the policy cannot see is a creep slower than `displacement`
//! per window and intermittent creep: a grain still for a whole window that the next
//! rearrangement would have moved is frozen out of it (a frozen grain feels no drag).
//!
//! **Why each condition.** *Nothing awake below*: a sleeper resting on an awake grain is
//! the pinned trap below, one layer up. *Amid stillness*: an awake grain resting on a
//! sleeper is pulled onto it by the whole of g, where on a grain falling with it it was
//! not, and chatters on it as on the plate near 1/(2 t_c) (measured in docs/notes/sleeping.md,
//! *Sleeping amid stillness*), so a grain beside a moving one does not sleep. *Bounce speed*
//! (`bounce_speed`, 0.01 l0/t0): a grain leaving a sleeper does so at no less than this
//! (and never below the TC bounce speed g·t_c, as off the plate), so one resting on the frozen bed returns
//! every 2v/g and hops v²/2g = 4·10⁻⁶ l0 rather than chattering every 2 t_c; only contacts
//! with sleepers change (docs/notes/sleeping.md, *Sleeping amid stillness*).
//!
//! **Contacts with a sleeper** (`collision::Contacts::sleeper_contact`, whose TC choice
//! is on the flying grain's clock alone):
//! - **impact faster than `wake.speed`** (normal closing speed, 0.1 l0/t0): the sleeper,
//!   the sleepers touching it, and the load resting on each woken grain, up the bed, wake
//!   (v = 0), and the collision is the ordinary one. The waker's rest spell restarts too,
//!   so two still grains that woke each other come to rest together;
//! - **softer**: the grain bounces off the sleeper as off a wall, with the TC rule on its
//!   own clock, and leaves at no less than the bounce speed;
//! - **squeezed**: a softer contact less than t_c after the grain's last collision, while
//!   it also touches the plate with the sleeper above it, or another sleeper opposite
//!   (normals more than 143° apart), wakes the sleeper as an impact does. Two immovable
//!   surfaces with no gap between them would otherwise trap the grain: the plate's v → −v
//!   sends it straight back into the sleeper, and the cycle repeats along a path as long
//!   as the gap (found in the 30-layer stress scene; `tests/sleep.rs` keeps it out). A
//!   grain on the plate meeting a sleeper beside or below it counts as squeezed too while
//!   it is faster than 0.05 l0/t0: any path between the plate and a sleeper retraces
//!   itself, and a grain wedged there kept 0.07–0.36 l0/t0 for ever; one merely rattling
//!   beside a sleeper is slower and leaves it asleep.
//!
//! At sync points, a grain faster than `wake.speed` also wakes the sleepers it touches.
//! Only a grain as fast as a waking impact wakes: a woken grain settling its last gap must
//! not wake the next one and so on through the bed. Woken one level only, a column under
//! the sleepers still resting on it was squeezed between them and the plate and rattled
//! near 1/t_c (docs/notes/sleeping.md), hence the load cascade.
//!
//! **Momentum** handed to the frozen bed (bounces, and the tiny momentum of a grain as it
//! falls asleep) is booked in [`MomentumLedger::bed_x`], so Σ v_x(t) − Σ v_x(0) equals
//! drag + plate + bed impulses to round-off (checked in `tests/sleep.rs` and the stress
//! suite). **No collapse**: sleepers never move, so a sleeping bed cannot shrink; the
//! bounce speed keeps bounces off sleepers from accumulating at one instant. **Counters**:
//! [`Counters::falls_asleep`], [`Counters::wakes`], [`Counters::sleeper_bounces`],
//! [`Counters::sleeper_syncs`] (Σ sleepers over sync points).
//!
//! **Velocity floor** (`collision.elastic_speed`, default 0 = off; DynamO's ElasticV): a
//! contact closing slower than it is elastic, so a resting contact chatters at the floor's
//! speed rather than at g·t_c. It is the rule of [`collision`], independent of sleeping,
//! and changes the dynamics of every slow contact, moving grains' included.
//!
//! **What it costs and moves** is measured against the converged model (t_c = 10⁻⁶, no
//! shortcut) in BENCHMARKS.md, *Fast default*, and its story is in
//! docs/notes/sleeping.md and docs/notes/fast-default.md. The criteria the stillness
//! policy replaced (slowness over a few sync points; static equilibrium of the pocket)
//! froze the sub-threshold creep and cost more than no sleeping, respectively, and are
//! gone.
//!
//! ## Observables ([`observe`]) and the steady state ([`steady`])
//! Sampled every `run.sample_interval` (default 0.1 t0), each only if asked for in
//! [`scenario::Observe`]: the flux q(t) = (1/L) Σ ū_x, ū_x each grain's mean v_x over the
//! sample interval (below); the kinetic energy per grain split
//! into horizontal and vertical parts; the v_x histogram (bins configurable, optionally per
//! height bin); height profiles of number density, mean v_x and flux density. The end of
//! the transient is found by MSER-5 truncation of q(t) (White 1997); the saturated flux is
//! the mean after it and its standard error comes from batch means with 20 batches
//! (Schmeiser 1982). Histograms and profiles are averaged over the same steady part.
//! [`steady::analyze`] is the same analysis as a standalone function of any series.
//! Whether the steady part is steady is [`stationarity`]'s test, also run at the end of every
//! run ([`RunOutput::stationarity`]): the means of its last and first thirds over the error
//! of their difference from q's integrated autocorrelation time (Sokal's window), z, with
//! the verdict `drifting` when |z| > `steady.drift_z` (3); and the error of q_sat from that
//! autocorrelation time, `q_sat_err_iat`, beside the batch-means `q_sat_stderr`.
//!
//! **Fluxes come from displacements** ([`displacement`]; `observe.flux_velocity`, default
//! `interval_mean`). Every flux an observer reports (q, its height profile, its split into
//! creep and saltation, the PDF's fast flux) is built from each grain's net displacement
//! over the sample interval divided by the interval, the exact time average of its v_x;
//! distributions (the PDF's counts, the classes, the energy) read the state at the sample
//! instant. The instant's v_x (`"instant"`, the engine's earlier reading) is biased
//! on a bed its contacts hold: under Strang the samples fall between the two half kicks,
//! and a held grain carries the half kick (a Δt_d/2, a its drag acceleration at rest) in
//! the sample and gives it back to its neighbours within the next few collisions, so it
//! samples as moving while it stays where it is; no choice of sample instant removes it,
//! since the held grain's response is locked to the kick's phase (measured:
//! docs/notes/flux-reading.md). `tests/flux_displacement.rs`
//! checks that the interval-mean q integrates to the grains' net displacement exactly.

//! ## Motion regimes and size segregation ([`regimes`], [`segregation`], [`surface`])
//! Two more observers, on by default (`observe.regimes`, `observe.segregation`), read the
//! same samples and change nothing in the dynamics (no RNG, no event; a run with them off
//! has the same events bit for bit, `tests/regimes.rs`).
//! - **Bed surface** y_s(t) ([`surface`]): the area-fraction profile in slabs of d_min/10
//!   from exact disk-chord areas; y_s is the highest height where it equals
//!   `observe.regimes.surface_fraction` (default ½) of the interior value, the largest mean
//!   over a window one mean diameter thick (which averages out the layering and needs no
//!   guess of where the bed is).
//! - **Classes** per grain sample: *rest* below `rest_speed`; *saltation* inside a
//!   contact-free flight whose apex rises more than `saltation_height` mean diameters above
//!   y_s; *creep* for every other moving sample. A flight runs between two contacts with
//!   grains (sleepers included) or the plate; a top-wall reflection does not end it. The
//!   event loop reports each contact to the observer before applying it, and each sync
//!   point before the drag kick, so the apex is the exact highest point of the flight's
//!   parabolas. A flight's samples are held and booked when it ends (deferred booking);
//!   flights open at the end of the run are classified from the apex reached so far. So
//!   q = q_creep + q_saltation at every sample up to round-off (resting grains' v_x goes to
//!   creep), and the steady values over q's steady part add up to q_sat. The criterion
//!   follows the grain-scale definitions of reptation and saltation by hop height (Durán,
//!   Claudin & Andreotti 2011; Durán, Andreotti & Claudin 2012); literature in [`regimes`].
//! - **Hops from the bed** ([`hops`], docs/model.md's reading and the lead criterion by
//!   default, `observe.regimes.criterion = "hop"`; the split above is the stricter
//!   contact-free one, `"free_flight"`): the same samples split again. The bed is the plate, the sleepers
//!   and every grain that touched the bed less than `bed_contact_time` (0.1 t0) ago; a hop
//!   runs from one bed contact to the next at least that much later, collisions with
//!   airborne grains and top-wall reflections do not end it, and it is saltation if its
//!   apex rises more than `saltation_height` mean diameters above its take-off height.
//!   Creep is rest, motion in the bed and low hops. Deferred booking as above, so the
//!   identity holds for this split too. Each steady grain sample is also booked to a
//!   height bin of the profiles, giving the number density of resting, creeping and
//!   saltating grains against height (`FluxSplit::density_*` of the hop split).
//! - **Velocity-PDF split**: the flux of grains faster than the steady PDF's interior
//!   minimum (NaN where it has none); **top-wall hits** per t0.
//! - **One shape for every split** ([`split`]): each criterion's result is a
//!   [`FluxSplit`] (per-sample q_creep, q_saltation and class fractions, steady means with
//!   errors, the share by number, flight counts, class densities, the split velocity), and
//!   [`RegimeSeries`] holds one per [`SplitCriterion`] beside the bed surface and the
//!   top-wall hits.
//! - **By number**: each split also reports the steady share of the moving grains that
//!   saltate (Σ saltating / Σ moving grain samples over q's steady part; for the PDF split
//!   the grains faster than its minimum): what a movie or the PDF's slow peak shows, where
//!   the flux share says what carries the transport. Both splits are computed in every
//!   job whichever leads; the criterion decides what movies colour grains by and which
//!   split `sweep aggregate` and the report name first.
//! - **Movie frames** ([`frames`], `observe.frames`, on by default): the last 120 samples'
//!   positions, flux velocities and lead-criterion classes, kept in the output, so a
//!   report shows the motion without replaying the job; Σ u / L of a frame is q(t) at its
//!   sample, which `tests/regimes.rs` checks.
//! - **Segregation**: mean centre heights of the large and the small grains and the index
//!   (ȳ_large − ȳ_small)/d_mean, with its own steady-state analysis; number-density
//!   profiles per size class in [`HeightProfiles`].
//!
//! [`Simulation::regimes_now`] gives, at the current sync point, the bed surface and each
//! grain's class as far as it is known then ([`RegimeNow`]: rest, creep, saltation, or in
//! flight with its apex so far; and [`HopNow`]: in the bed, hop, saltation), for rendering
//! a run. What the observers cost is measured
//! in BENCHMARKS.md ("Regimes and segregation").
//!
//! ## The grain-borne shear stress ([`grain_stress`])
//! With the height profiles on, τ_g(y) = (1/L) Σ over the grains with centre above y of
//! the drag force the engine applies to them (each kick's impulse over its duration, unit
//! mass), per profile bin, averaged over q's steady part with batch-means errors
//! ([`GrainStress`]). At the plate it is the whole drag on the grains per unit width, which
//! `tests/grain_stress.rs` checks against the momentum ledger. Sleeping grains are not
//! kicked and add nothing.
//!
//! ## Observers ([`observe`], `observers/observer.rs`)
//! Every observer implements one interface: built from the scenario (absent when not asked
//! for), told of each sample, contact, sync point and drag kick, and finished into a typed
//! record; [`observe::Observers`] calls them all. A record leaves the engine as named
//! fields ([`record`]), which the sweep crate stores through its schema. How to add one:
//! docs/developing.md, *Adding an observable*.
//!
//! ## Adaptive run length ([`stopping`])
//! Off by default (`stop.enabled = false`): every run lasts `run.t_end`, as before. On,
//! `run.t_end` is the maximum, and the run ends at the first check (every
//! `stop.check_interval`, rounded to whole drag intervals, and at `run.t_end`) where
//! - the transient is over: MSER's cut lies strictly inside its search range (a cut at the
//!   edge means q(t) still drifts);
//! - the steady part lasts at least `stop.min_steady`;
//! - the error of q_sat is at most max(`stop.target_rel_err` · |q_sat|, `stop.abs_err`).
//!   The error is the larger of the reported batch-means error and one from batches four
//!   times longer, since a short run has short batches and batch means then underestimate
//!   the error.
//! - with `stop.require_stationary`: the steady part passes the stationarity test (below),
//!   and the error from q's integrated autocorrelation time meets the target too.
//!
//! The absolute floor `abs_err` (l0²/t0) is what lets a run with q_sat ≈ 0 (below
//! threshold) stop, since no relative target can be met there; with the defaults it takes
//! over below q_sat = 10⁻³ / 0.02 = 0.05. A check is one MSER pass over the series
//! (microseconds); the decision reads only the simulated series and the sync count, never
//! the wall clock, so it is deterministic and a restored checkpoint stops at the same sync
//! point. A stopped run is a prefix, bit for bit, of the run to `run.t_end`
//! (`tests/adaptive_stop.rs`). [`RunOutput::stop`] records the rule that ended the run
//! (`max_time`, `rel_err`, `abs_err`), when, and the rule's parameters. What a run cannot
//! see, the rule cannot see either: a relaxation slower than the steady part, or switching
//! between long-lived states near threshold, is not in the per-run error (BENCHMARKS.md,
//! "Adaptive run length", measures both).
//!
//! ## Choices docs/model.md leaves open
//! | parameter | default | why |
//! |---|---|---|
//! | `drag.interval` Δt_d | 0.01 t0 | ≪ the linear relaxation time 1/γ = 1 t0 and the flight time of a one-diameter hop (≈ 0.4 t0); see BENCHMARKS.md |
//! | `drag.scheme` | `strang` | second order at the same cost as first-order Lie splitting |
//! | `drag.cd_model` | `dallavalle` | the form grain-scale sediment models use; between the sphere curve (Schiller–Naumann, +2 % to +30 % above it) and Cheng's natural grains; closed-form kick |
//! | `drag.density_ratio` ρ_f/ρ_p | 0.168 | Dallavalle's fast-slip limit C_D∞ ρ_f/ρ_p = 0.0667 is then the quadratic law's `cd_rho` (to 0.03 %), so the two laws differ only where Re is finite: a grain six times denser than the fluid (a heavy mineral, ρ_p ≈ 6 g/cm³, in water) |
//! | `drag.viscosity` ν | 0.1 l0²/t0 | water (10⁻⁶ m²/s) for a small grain of 0.25 mm (l0 = 0.5 mm, t0 = √(12 l0/g) = 24.7 ms; 0.108 with g read as the buoyancy-reduced gravity). The slow-slip limit is then γ = 1.16/t0 for a small grain, close to the linear law's γ = 1: the default interpolates between docs/model.md's two laws (the settling speeds at ν/10, ν and 10ν: `docs/drag.md`, *The defaults in numbers*) |
//! | `fluid.feedback` | absent (off: the fixed profile) | the source's model; present, the grains slow the fluid (docs/model.md, *Fluid feedback*) |
//! | `fluid.feedback.density_ratio`, `.viscosity` | the empirical law's (0.168, 0.1 l0²/t0) | one fluid for the drag and the column; ρ_p is the small grain's 2-D density 16/π, so ρ_f ≈ 0.856; under the quadratic law C_D = `cd_rho`/ratio = 0.397 must lie in [0.3, 100] |
//! | `fluid.feedback.response_time` T_f | 1 t0 | about a saltation hop's flight time, ≥ 10 Δt_d; q and the bed-surface fluid speed stay within 1.3 σ of T_f = 0.1 across 0.1–4 t0 at log u* = 10 (BENCHMARKS.md, *Fluid feedback*) |
//! | `fluid.feedback.resolution` Δy | 0.05 l0 | a tenth of a small diameter, the bed surface's slab; no measurable effect from 0.0125 to 0.4 l0 at log u* = 10, nor on the cost (BENCHMARKS.md, *Fluid feedback*) |
//! | TC elastic collision | r = 1 and β = −1 | an elastic TC collision conserves energy exactly |
//! | `grains.init` | `bed`, six layers, speed 0.01 | N = layers × round(L / mean d); seeded deposition, each grain at the lowest of 16 random x positions, 10⁻³ d clearance |
//! | sizes | exactly round(0.2 N) large grains, shuffled by the seed | fixes the mixture across seeds |
//! | `steady.mser_batch`, `steady.batches` | 5, 20 | MSER-5 and Schmeiser's 10–30 batches |
//! | `steady.drift_z` | 3 | the stationarity test's threshold on \|z\| ([`stationarity`]): 0.27 % two-sided for a normal z; more on the model's beds, whose q still relaxes after the MSER cut (the false alarms measured: BENCHMARKS.md, *Stationarity test*) |
//! | `stop` | off; on: `target_rel_err` 0.02, `abs_err` 10⁻³ l0²/t0, `min_steady` 50 t0, `check_interval` 1 t0, `require_stationary` false | off leaves every run as it was. The floor takes over where 2 % of q_sat is below 10⁻³ (q_sat < 0.05: creep at most). Above threshold the steady part, not the 2 % target, sets the stop: a short steady part carries the slow relaxation after the transient into q_sat, and 50 t0 is where that bias fell to about the noise (BENCHMARKS.md, "Adaptive run length"). A check costs microseconds, so 1 t0 keeps the overshoot small |
//! | `observe.pdf` bins | 80 over −2.125 … 17.875 l0/t0 (a bin centred on 0) | out-of-range samples are counted, not dropped silently; put a bin centre, not an edge, at 0 ([`scenario::PdfConfig`]) |
//! | `sleep.policy` | `off` (the model); `stillness` in the production preset | see *Sleeping grains* and BENCHMARKS.md, *Fast default* |
//! | `sleep.policy.stillness` | `window` 100 sync points, `displacement` 0.01 l0, `contact_gap` 0.01 l0, `bounce_speed` 0.01 l0/t0 | 1 t0 of stillness; 2 % of a small diameter, far above TC rattling (≈ g·t_c² a bounce) and far below a creeping grain's travel over the window; the gap ≥ a woken grain's fall over one Δt_d (6·10⁻⁴) so a wake reaches the next layer; the bounce speed v makes a resting grain's hops off sleepers v/(g·t_c) times rarer ([`scenario::Stillness`], `tests/sleep.rs`) |
//! | `sleep.wake.speed` | 0.1 l0/t0 | far above what a rattling grain reaches (≈ g·t_c), low enough that a grain rolling over the frozen bed wakes it ([`scenario::WakeRule`]) |
//! | `collision.elastic_speed` | 0 (off) | off in the model: a floor changes every slow contact, moving grains' included. The production preset's value and what it costs and moves are in *Numerics presets* and BENCHMARKS.md, *Fast default* (its story: docs/notes/sleeping.md, *The velocity floor at the issue's protocol*) |
//! | `observe.flux_velocity` | `interval_mean` | a flux counts what crosses a line, i.e. the grains' net displacements; the instant's v_x (`instant`) reads half a drag kick on a held bed, a spurious flux where the bed is at rest (*Observables*). |
//! | `observe.regimes.rest_speed` | 0.05 l0/t0 | the sleeping shortcut's notion of rest: 10 t0 to move one small diameter (the old slowness criterion's rest speed), while a one-diameter hop starts at √(2 g d) ≈ 3.5 and TC rattling is ≈ g·t_c |
//! | `observe.regimes.surface_fraction` | ½ | the issue's half-density surface; a parameter because the surface of a sheared, dilating bed is not sharp |
//! | `observe.regimes.saltation_height` | 2 mean diameters | docs/model.md's own words: creep includes hops of about a diameter, saltation is trajectories several diameters high; 2 d is the lowest rise that is no longer "about one" (the default was 1 d until 2026-12-24; the onsets at 1, 1.5, 2 and 3 d are in docs/notes/onset-saltation-height.md) |
//! | `observe.regimes.criterion` | `hop` | docs/model.md (*Regimes and the flux split*): a collision between two airborne grains puts neither back on the bed, so a hop ends on the bed, not at any contact; `free_flight` keeps the contact-free reading as an option ([`hops`], docs/notes/hops.md) |
//! | `observe.regimes.hop_reference` | `take_off` | a hop is saltation if its apex rises `saltation_height` above the centre height of the bed contact that began it; with the bed surface y_s instead (`bed_surface`), the bed's rise in sheet flow hides most of the saltation (measured in docs/notes/hops.md) |
//! | `observe.regimes.bed_contact_time`, `bed_speed` | 0.1 t0, 1 l0/t0 | what "in the bed" means for a hop: touched the bed that recently and that slow (why each, and what they move: [`scenario::RegimesConfig`], docs/notes/hops.md) |
//! | `observe.frames` | the last 120 samples, every sample | an 8-second loop at 15 frames a second of the steady end of the run, about 13 bytes a grain a frame ([`scenario::FramesConfig`]) |
//!
//! ## Numerics presets
//! The numerical choices docs/model.md leaves to the method (t_c, the velocity floor, Δt_d and
//! the splitting, sleeping) are bundled as a named [`Numerics`] preset, each value in one
//! place ([`numerics`]). [`Scenario::default()`] carries [`Numerics::Model`] (docs/model.md's
//! t_c = 10⁻⁶, no shortcut): the converged reference. The `sweep` runner applies
//! [`Numerics::Production`] unless a definition or `sweep single --numerics` names another,
//! and an explicit field always wins over the preset. **Production** is t_c = 10⁻⁵, the
//! velocity floor 0.1 l0/t0 and sleeping under the stillness policy.
//!
//! What production costs and moves, point by point against the converged model and
//! against bare t_c = 10⁻⁵, is measured in BENCHMARKS.md, *Fast default* (how the preset
//! was chosen: docs/notes/fast-default.md).
//!
//! ## Known cost: resting contacts under the TC model
//! Inelastic grains resting on each other (and on the elastic plate) under gravity collide
//! about every t_c per contact, so a bed at rest or creeping costs of the order of
//! (contacts)/t_c events per t0, while a mobile bed costs its grains' real flights and
//! collisions; t_c trades that cost against a bias of the saturated flux. The measured
//! costs per u* and the cost–bias table of every numerical knob are in BENCHMARKS.md
//! ("The speed target per u*", "Run time against error").
//!
//! Two degenerate cases are resolved explicitly, because each would otherwise repeat one
//! event at one instant forever: a grain resting exactly on the plate (v_y = 0) leaves it at
//! no less than g·t_c, and a touching pair whose closing speed is below what f64 can
//! resolve against the grains' speeds is not scheduled ([`flight::pair_contact_time`]).
//! `tests/stress.rs` runs the extreme scenes that found them.
//!
//! **No job hangs** (`simulation/guard.rs`). Whatever degenerate case comes next, a loop
//! whose events stop advancing time is stopped: every 2²¹ events of a drag interval the
//! simulated time they took is compared with the least a legitimate bed needs, at
//! 10⁴ · N / min(t_c, Δt_d) events per t0 (100× the densest legitimate rattle measured, the
//! monodisperse crystal's ≈ 100 changes per grain per t_c). Below it, the step fails with
//! [`SimError::Trapped`], naming the busiest grains (id, position, velocity, asleep or not)
//! and the events that repeat; a Zeno trap trips within a few windows, seconds of CPU. The
//! check reads event counts and simulated time only, so it is deterministic.
//!
//! ## Harnesses and the event hook
//! The benchmark scenes and timing loops (`perf`) and the stress scenes with their checked
//! run loop (`stress`) are harnesses, not the engine: they are compiled only with the
//! `harness` feature (on for this crate's own tests, examples and benches, and for the
//! `sweep` crate's `sweep bench`). Tests reach into the event loop through
//! [`Simulation::step_with`] and an [`EventHandler`] that is shown every event before it is
//! executed and may stop the loop; [`Simulation::step`] passes `()`, which shows nothing.
//! Read-only diagnostics (largest overlap, total energy, the brute-force next event) are
//! in `inspect`, a harness too: the methods it adds to `Simulation` exist only with the
//! feature, so they are not the engine's API.

// The source is grouped as the data flows: physics (one event), the loop (`simulation`),
// observers (what a run records), configuration (`scenario`, `numerics`), records
// (`output`), harnesses. Configuration and physics know nothing of each other: a scenario
// becomes physics in one place, `simulation/params.rs`. Each module is also re-exported at
// the root for users of the crate, so a path such as `sediment_core::collision` names it
// wherever it lives; inside the crate, imports name the real path
// (`crate::physics::collision`), so the structure shows in them.
#[cfg(feature = "harness")]
pub mod harness;
pub mod numerics;
pub mod observers;
pub mod output;
pub mod physics;
pub mod scenario;
pub mod simulation;

#[cfg(feature = "harness")]
pub use harness::{inspect, perf, stress};
pub use observers::{
    displacement, fluid as fluid_observer, frames, grain_stress, hops, observe, record, regimes,
    segregation, split, stationarity, steady, stopping, surface, velocity_pdf,
};
pub use physics::{
    bed, cells, collision, drag, event, event_queue, flight, fluid, fluid_column, grain, roots,
};

pub use event::Contact;
pub use frames::FrameClass;

pub use hops::HopNow;
pub use numerics::Numerics;
pub use output::{
    Counters, EnergySeries, FluidFeedback, FluxSeries, FluxSplit, GrainStress, HeightProfiles,
    MovieFrames, RegimeSeries, RunOutput, SegregationSeries, SplitCriterion, Stationarity,
    SteadyState, StopReason, StopRecord, VelocityPdf,
};
pub use regimes::{RegimeNow, RegimeSnapshot};
pub use scenario::{Profile, Scenario, ScenarioError};
pub use simulation::{
    BedGrain, BedMismatch, BedState, Checkpoint, EnergyLedger, EventBudget, EventHandler,
    MomentumLedger, SimError, Simulation, BED_MAX_OVERLAP,
};

/// Version of the engine, stored in every job file.
pub const ENGINE_VERSION: &str = env!("CARGO_PKG_VERSION");
