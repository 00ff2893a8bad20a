//! FMU-state serialisation: the dynamic state of the mpc (see `crate::state_visit`).

use super::problem::Group;
use super::{Planner, Stats};
use crate::state_visit::{StateVisitor, VisitState};

fn slice(xs: &mut [f64], v: &mut dyn StateVisitor) {
    for x in xs {
        v.f64(x);
    }
}

/// The group's state, its accepted plan and the solver's warm start (which decides the
/// next plan); the model, the condensed problem and the workspaces follow from the
/// parameters (the bounds and the linear term are recomputed at every solve).
impl<const NZ: usize, const NW: usize, const NY: usize> VisitState for Group<NZ, NW, NY> {
    fn visit_state(&mut self, v: &mut dyn StateVisitor) {
        let Group {
            nd: _,
            model: _,
            step_d: _,
            start: _,
            decay_end: _,
            select: _,
            felt_margin: _,
            alone_band: _,
            tilt_coupling: _,
            rate_band: _,
            horizon: _,
            map: _,
            admm,
            felt,
            cost_scale: _,
            m_theta: _,
            theta: _,
            q: _,
            lo: _,
            hi: _,
            limits: _,
            leg_bounds: _,
            z,
            plan,
            plan_age,
            applied,
            held,
            held_side,
            cab_travel: _,
        } = self;
        z.visit_state(v);
        slice(plan, v);
        plan_age.visit_state(v);
        applied.visit_state(v);
        held.visit_state(v);
        held_side.visit_state(v);
        slice(&mut admm.x, v);
        slice(&mut admm.z, v);
        slice(&mut admm.y, v);
        v.u32(&mut admm.rung);
        if let Some((_, admm)) = felt {
            slice(&mut admm.x, v);
            slice(&mut admm.z, v);
            slice(&mut admm.y, v);
            v.u32(&mut admm.rung);
        }
    }
}

impl<const TZ: usize, const TY: usize, const HY: usize> VisitState for Planner<TZ, TY, HY> {
    fn visit_state(&mut self, v: &mut dyn StateVisitor) {
        let Planner {
            surge_pitch,
            sway_roll,
            heave,
            yaw,
            sample_period: _,
            max_iterations: _,
            fraction: _,
            fd301: _,
            since_solve,
            started,
            stats,
            demand,
            lookahead: _,
            legs: _,
            tilt: _,
            cab_frame: _,
            cab_room: _,
        } = self;
        surge_pitch.visit_state(v);
        sway_roll.visit_state(v);
        heave.visit_state(v);
        yaw.visit_state(v);
        for s in since_solve.iter_mut() {
            s.visit_state(v);
        }
        started.visit_state(v);
        let Stats {
            solves,
            fallbacks,
            capped,
            max_iterations,
            max_step_iterations,
            iterations: _,
        } = stats;
        for c in [solves, fallbacks, capped] {
            let mut lo = *c as u32;
            let mut hi = (*c >> 32) as u32;
            v.u32(&mut lo);
            v.u32(&mut hi);
            *c = u64::from(lo) | (u64::from(hi) << 32);
        }
        v.u32(max_iterations);
        v.u32(max_step_iterations);
        demand.visit_state(v);
    }
}
