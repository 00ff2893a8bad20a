//! The hexapod's parameters (`modelDescription/variables/80-hexapod.xml`): read, and checked
//! at initialisation with a message that names the parameter to change.

use super::guard::Coordinates;
use super::kinematics::{Actuators, Geometry, Pose};
use crate::params::{ParamError, ParamSource, finite, positive};
use crate::variables::enums::kinematics;
use crate::variables::names::{self, hexapod};
use nalgebra::Vector3;

/// The names of the six joints' coordinates (x, y, z) of the base and of the platform.
pub(crate) const BASE: [[&str; 3]; 6] = {
    use hexapod::base::*;
    joints(JOINT_X, JOINT_Y, JOINT_Z)
};
pub(crate) const PLATFORM: [[&str; 3]; 6] = {
    use hexapod::platform::*;
    joints(JOINT_X, JOINT_Y, JOINT_Z)
};
pub(crate) const AZIMUTH: [&str; 6] = hexapod::crank::JOINT_AZIMUTH;

/// The six joints' (x, y, z) from the three generated per-coordinate arrays.
const fn joints(
    x: [&'static str; 6],
    y: [&'static str; 6],
    z: [&'static str; 6],
) -> [[&'static str; 3]; 6] {
    let mut out = [[x[0], y[0], z[0]]; 6];
    let mut i = 1;
    while i < 6 {
        out[i] = [x[i], y[i], z[i]];
        i += 1;
    }
    out
}

/// Joints closer than this are taken as coincident, m.
const COINCIDENT: f64 = 1e-3;

/// The largest ratio of the neutral Jacobian's singular values accepted: beyond it a small
/// actuator error moves the platform by orders of magnitude more (a near-singular pose).
const CONDITION: f64 = 1e4;

/// `platform.kinematics`: `None` for `box`, `Some(rotary)` for the hexapods; refused with the
/// FD301 port.
pub fn kinematics(src: &dyn ParamSource) -> Result<Option<bool>, ParamError> {
    let k = src.integer(names::platform::KINEMATICS);
    let rotary = match k {
        kinematics::BOX => return Ok(None),
        kinematics::HEXAPOD => false,
        kinematics::HEXAPOD_ROTARY => true,
        v => {
            return Err(ParamError::new(
                names::platform::KINEMATICS,
                format!("unknown value {v} (box = 1, hexapod = 2, hexapodRotary = 3)"),
            ));
        }
    };
    if src.boolean(names::fd301::ENABLED) {
        return Err(ParamError::new(
            format!("{}, {}", names::platform::KINEMATICS, names::fd301::ENABLED),
            "the Force Dynamics 301 port has its own mechanism: set platform.kinematics = box \
             with fd301.enabled = true",
        ));
    }
    Ok(Some(rotary))
}

fn vector(src: &dyn ParamSource, names: [&str; 3]) -> Result<Vector3<f64>, ParamError> {
    Ok(Vector3::new(
        finite(src, names[0])?,
        finite(src, names[1])?,
        finite(src, names[2])?,
    ))
}

/// Reads and checks the geometry and the actuators' limits (module documentation).
pub fn read(src: &dyn ParamSource, rotary: bool) -> Result<(Geometry, Coordinates), ParamError> {
    let mut base = [Vector3::zeros(); 6];
    let mut platform = [Vector3::zeros(); 6];
    for i in 0..6 {
        base[i] = vector(src, BASE[i])?;
        platform[i] = vector(src, PLATFORM[i])?;
    }
    let neutral_height = finite(src, hexapod::NEUTRAL_HEIGHT)?;
    let (actuators, limits) = if rotary {
        let crank = positive(src, hexapod::crank::LENGTH)?;
        let rod = positive(src, hexapod::rod::LENGTH)?;
        let mut arm = [Vector3::zeros(); 6];
        for (a, name) in arm.iter_mut().zip(AZIMUTH) {
            let (s, c) = crate::math::sin_cos(finite(src, name)?);
            *a = Vector3::new(c, s, 0.0);
        }
        (
            Actuators::Rotary { crank, rod, arm },
            limits_of(src, &ROTARY)?,
        )
    } else {
        (Actuators::Linear, limits_of(src, &LINEAR)?)
    };
    let g = Geometry {
        base,
        platform,
        neutral_height,
        actuators,
    };
    check(&g, &limits, rotary)?;
    Ok((g, limits))
}

/// The names of one kind's limits: travel (min, max), velocity, acceleration, planning.
pub struct LimitNames {
    pub min: &'static str,
    pub max: &'static str,
    pub velocity: &'static str,
    pub acceleration: &'static str,
    pub planning: &'static str,
}

/// The linear actuators' limits.
const LINEAR: LimitNames = LimitNames {
    min: hexapod::actuator::MIN_LENGTH,
    max: hexapod::actuator::MAX_LENGTH,
    velocity: hexapod::actuator::MAX_VELOCITY,
    acceleration: hexapod::actuator::MAX_ACCELERATION,
    planning: hexapod::actuator::PLANNING_ACCELERATION,
};

/// The cranks' limits.
const ROTARY: LimitNames = LimitNames {
    min: hexapod::crank::MIN_ANGLE,
    max: hexapod::crank::MAX_ANGLE,
    velocity: hexapod::crank::MAX_RATE,
    acceleration: hexapod::crank::MAX_ACCELERATION,
    planning: hexapod::crank::PLANNING_ACCELERATION,
};

fn limits_of(src: &dyn ParamSource, n: &LimitNames) -> Result<Coordinates, ParamError> {
    let min = finite(src, n.min)?;
    let max = finite(src, n.max)?;
    if max <= min {
        return Err(ParamError::new(
            format!("{}, {}", n.min, n.max),
            format!("the travel must have max > min, got [{min}, {max}]"),
        ));
    }
    let velocity = positive(src, n.velocity)?;
    let acceleration = positive(src, n.acceleration)?;
    let planning = positive(src, n.planning)?;
    if planning > acceleration {
        return Err(ParamError::new(
            n.planning,
            format!(
                "must not exceed {} = {acceleration}, got {planning}",
                n.acceleration
            ),
        ));
    }
    Ok(Coordinates {
        min,
        max,
        velocity,
        acceleration,
        planning,
    })
}

/// The geometry's checks at neutral: distinct joints, every actuator reachable and inside its
/// travel with room to move, a pose far from singular.
fn check(g: &Geometry, limits: &Coordinates, rotary: bool) -> Result<(), ParamError> {
    let joint = |names: &[[&str; 3]; 6], i: usize| {
        format!("{}, {}, {}", names[i][0], names[i][1], names[i][2])
    };
    for (names, joints, what) in [
        (&BASE, &g.base, "base"),
        (&PLATFORM, &g.platform, "platform"),
    ] {
        for i in 0..6 {
            for j in i + 1..6 {
                let d = (joints[i] - joints[j]).norm();
                if d < COINCIDENT {
                    return Err(ParamError::new(
                        format!("{}; {}", joint(names, i), joint(names, j)),
                        format!(
                            "{what} joints {} and {} coincide ({:.3} mm apart): each actuator needs its own joint",
                            i + 1,
                            j + 1,
                            d * 1e3
                        ),
                    ));
                }
            }
        }
    }
    let neutral = Pose::default();
    let lengths = g.lengths(&neutral);
    let travel = if rotary { ROTARY } else { LINEAR };
    let Some((q, jac)) = g.inverse_with_jacobian(&neutral) else {
        let i = (0..6)
            .find(|&i| {
                let mut one = *g;
                one.platform = [g.platform[i]; 6];
                one.base = [g.base[i]; 6];
                one.inverse(&neutral).is_none()
            })
            .unwrap_or(0);
        return Err(ParamError::new(
            format!("{}, {}", hexapod::NEUTRAL_HEIGHT, joint(&PLATFORM, i)),
            format!(
                "actuator {} cannot reach its platform joint at neutral ({:.4} m from its base joint): \
                 check the joints, hexapod.neutralHeight and, for cranks, hexapod.crank.length and hexapod.rod.length",
                i + 1,
                lengths[i]
            ),
        ));
    };
    // The neutral pose needs room to move: at least 1 % of the travel on either side.
    let margin = 0.01 * (limits.max - limits.min);
    let unit = if rotary { "rad" } else { "m" };
    for (i, qi) in q.iter().enumerate() {
        if *qi < limits.min + margin || *qi > limits.max - margin {
            return Err(ParamError::new(
                format!(
                    "{}, {}, {}",
                    travel.min,
                    travel.max,
                    hexapod::NEUTRAL_HEIGHT
                ),
                format!(
                    "actuator {} is at {qi:.4} {unit} at neutral, outside or at the end of its travel \
                     [{}, {}] {unit}: the neutral pose must leave every actuator room to move",
                    i + 1,
                    limits.min,
                    limits.max
                ),
            ));
        }
    }
    // The Frobenius condition number ‖J‖·‖J⁻¹‖ (≥ the 2-norm one; no SVD needed).
    let condition = jac
        .try_inverse()
        .map_or(f64::INFINITY, |inv| jac.norm() * inv.norm());
    if condition.is_nan() || condition > CONDITION {
        return Err(ParamError::new(
            format!(
                "{}, {}",
                hexapod::base::NAMES.joint1_x,
                hexapod::platform::NAMES.joint1_x
            ),
            format!(
                "the neutral pose is singular or nearly so (Jacobian condition number {condition:.3e} > {CONDITION:e}): \
                 the joints as entered cannot hold the platform in every direction; check them against the drawing"
            ),
        ));
    }
    Ok(())
}
