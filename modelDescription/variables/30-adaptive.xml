<?xml version="1.0" encoding="UTF-8"?>
<!-- Coordinated adaptive washout (Parrish, Dieudonne and Martin 1975; [P] 2.2, Eqs 7-18; docs/algorithms.md 3).
     Weights and gains are SI values of dimension-mixed cost terms, hence unit "1".
     Fixed: the filter coefficients d, e, k and the initial values P (they define the initial state).
     Tunable: weights, rho, adaptation gains G and the bounds. -->
<Variables>
  <!-- Pitch/surge mode, [P] Eqs 7-12 (docs/algorithms.md 3.1). -->
  <Real name="adaptive.x.d" causality="parameter" variability="fixed" unit="1/s" start="1.5" min="0"
        description="d_x: velocity feedback of the surge filter S''=lambda a_I - d S' - e S, [P] Eq. 7"
        source="[P] Table 3 (zeta 0.75, omega_n 1 rad/s), d = 2 zeta omega_n (docs/algorithms.md §3.3, inference on the mapping)"/>
  <Real name="adaptive.x.e" causality="parameter" variability="fixed" unit="1/s2" start="0.852092" min="0"
        description="e_x: position feedback of the surge filter, [P] Eq. 7"
        source="tuned: cargo xtask tune --algorithm adaptive --budget 840, then --preset (its result) --budget 330, default 6-DOF envelope, scenario library (docs/assessment.md, How the defaults were obtained); was 1.0 ([P] values: presets/paper.ssv)"/>
  <Real name="adaptive.x.w1" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_x1: weight of the pitch-rate error (rate_A - rate_S)^2 in J_x, [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.x.w2" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_x2: weight of the surge velocity squared in J_x (times rho_x), [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.x.w3" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_x3: weight of the surge position squared in J_x (times rho_x), [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.x.w4" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_x4: weight of the simulator pitch rate squared in J_x (times rho_x), [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.x.w5" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_x5: weight of the simulator pitch angle squared in J_x (times rho_x), [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.x.w6" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_x6: weight of (lambda_x - P_lambda)^2 in J_x, [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.x.w7" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_x7: weight of (gamma_x - P_gamma)^2 in J_x, [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.x.w8" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_x8: weight of (delta_x - P_delta)^2 in J_x, [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.x.rho" causality="parameter" variability="tunable" unit="1" start="0.266364" min="0"
        description="rho_x: workspace weight multiplying W_x2..W_x5 in J_x, [P] Eq. 9 (undefined in [P])"
        source="tuned: cargo xtask tune --algorithm adaptive --budget 840, then --preset (its result) --budget 330, default 6-DOF envelope, scenario library (docs/assessment.md, How the defaults were obtained); was 1.0 ([P] values: presets/paper.ssv)"/>
  <Real name="adaptive.x.gain.lambda" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="G_lambdax: steepest-descent gain of the translational scale lambda_x, [P] Eq. 10 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.x.gain.gamma" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="G_gammax: steepest-descent gain of the tilt gain gamma_x, [P] Eq. 11 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.x.gain.delta" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="G_deltax: steepest-descent gain of the rotational scale delta_x, [P] Eq. 12 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.x.initial.lambda" causality="parameter" variability="fixed" unit="1" start="0.0990756" min="0"
        description="P_lambda: initial value of lambda_x and its reference in J_x, [P] Eq. 9"
        source="tuned: cargo xtask tune --algorithm adaptive --budget 840, then --preset (its result) --budget 330, default 6-DOF envelope, scenario library (docs/assessment.md, How the defaults were obtained); was 1.0 ([P] values: presets/paper.ssv)"/>
  <Real name="adaptive.x.initial.gamma" causality="parameter" variability="fixed" unit="rad.s/m" start="4.56883" min="0"
        description="P_gamma: initial value of the tilt gain gamma_x (tilt rate per m/s2 of inertial specific force) and its reference in J_x, [P] Eq. 9"
        source="tuned: cargo xtask tune --algorithm adaptive --budget 840, then --preset (its result) --budget 330, default 6-DOF envelope, scenario library (docs/assessment.md, How the defaults were obtained); was 2.0 ([P] values: presets/paper.ssv)"/>
  <Real name="adaptive.x.initial.delta" causality="parameter" variability="fixed" unit="1" start="1.0" min="0" max="1"
        description="P_delta: initial value of delta_x and its reference in J_x, [P] Eq. 9"
        source="docs/algorithms.md §3.3 (inference)"/>
  <!-- Roll/sway mode, [P] Eqs 7-12 (same pattern with y for x and phi for theta; docs/algorithms.md 3.1). -->
  <Real name="adaptive.y.d" causality="parameter" variability="fixed" unit="1/s" start="1.5" min="0"
        description="d_y: velocity feedback of the sway filter S''=lambda a_I - d S' - e S, [P] Eq. 7"
        source="[P] Table 3 (zeta 0.75, omega_n 1 rad/s), d = 2 zeta omega_n (docs/algorithms.md §3.3, inference on the mapping)"/>
  <Real name="adaptive.y.e" causality="parameter" variability="fixed" unit="1/s2" start="0.275252" min="0"
        description="e_y: position feedback of the sway filter, [P] Eq. 7"
        source="tuned: cargo xtask tune --algorithm adaptive --budget 840, then --preset (its result) --budget 330, default 6-DOF envelope, scenario library (docs/assessment.md, How the defaults were obtained); was 1.0 ([P] values: presets/paper.ssv)"/>
  <Real name="adaptive.y.w1" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_y1: weight of the roll-rate error (rate_A - rate_S)^2 in J_y, [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.y.w2" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_y2: weight of the sway velocity squared in J_y (times rho_y), [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.y.w3" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_y3: weight of the sway position squared in J_y (times rho_y), [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.y.w4" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_y4: weight of the simulator roll rate squared in J_y (times rho_y), [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.y.w5" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_y5: weight of the simulator roll angle squared in J_y (times rho_y), [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.y.w6" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_y6: weight of (lambda_y - P_lambda)^2 in J_y, [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.y.w7" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_y7: weight of (gamma_y - P_gamma)^2 in J_y, [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.y.w8" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_y8: weight of (delta_y - P_delta)^2 in J_y, [P] Eq. 9 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.y.rho" causality="parameter" variability="tunable" unit="1" start="17.5291" min="0"
        description="rho_y: workspace weight multiplying W_y2..W_y5 in J_y, [P] Eq. 9 (undefined in [P])"
        source="tuned: cargo xtask tune --algorithm adaptive --budget 840, then --preset (its result) --budget 330, default 6-DOF envelope, scenario library (docs/assessment.md, How the defaults were obtained); was 1.0 ([P] values: presets/paper.ssv)"/>
  <Real name="adaptive.y.gain.lambda" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="G_lambday: steepest-descent gain of the translational scale lambda_y, [P] Eq. 10 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.y.gain.gamma" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="G_gammay: steepest-descent gain of the tilt gain gamma_y, [P] Eq. 11 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.y.gain.delta" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="G_deltay: steepest-descent gain of the rotational scale delta_y, [P] Eq. 12 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.y.initial.lambda" causality="parameter" variability="fixed" unit="1" start="0.175818" min="0"
        description="P_lambda: initial value of lambda_y and its reference in J_y, [P] Eq. 9"
        source="tuned: cargo xtask tune --algorithm adaptive --budget 840, then --preset (its result) --budget 330, default 6-DOF envelope, scenario library (docs/assessment.md, How the defaults were obtained); was 1.0 ([P] values: presets/paper.ssv)"/>
  <Real name="adaptive.y.initial.gamma" causality="parameter" variability="fixed" unit="rad.s/m" start="1.15914" min="0"
        description="P_gamma: initial value of the tilt gain gamma_y (tilt rate per m/s2 of inertial specific force) and its reference in J_y, [P] Eq. 9"
        source="tuned: cargo xtask tune --algorithm adaptive --budget 840, then --preset (its result) --budget 330, default 6-DOF envelope, scenario library (docs/assessment.md, How the defaults were obtained); was 2.0 ([P] values: presets/paper.ssv)"/>
  <Real name="adaptive.y.initial.delta" causality="parameter" variability="fixed" unit="1" start="1.0" min="0" max="1"
        description="P_delta: initial value of delta_y and its reference in J_y, [P] Eq. 9"
        source="docs/algorithms.md §3.3 (inference)"/>
  <!-- Yaw mode, [P] Eqs 13-15 (docs/algorithms.md 3.1, 3.2). -->
  <Real name="adaptive.yaw.k1" causality="parameter" variability="fixed" unit="1/s2" start="0.1" min="0"
        description="k_psi1: feedback of the yaw-angle integral, psi'_S = delta_psi psi'_A - k_psi1 int(psi_S) - k_psi2 psi_S, [P] Eq. 13"
        source="docs/algorithms.md §3.3 (inference, no source found)"/>
  <Real name="adaptive.yaw.k2" causality="parameter" variability="fixed" unit="1/s" start="1.0" min="0"
        description="k_psi2: feedback of the yaw angle, [P] Eq. 13"
        source="docs/algorithms.md §3.3 (inference, no source found)"/>
  <Real name="adaptive.yaw.w1" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_psi1: weight of the simulator yaw rate squared in J_psi (times rho_psi), [P] Eq. 14 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.yaw.w2" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_psi2: weight of the simulator yaw angle squared in J_psi (times rho_psi), [P] Eq. 14 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.yaw.w3" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_psi3: weight of (delta_psi - P_psi)^2 in J_psi, [P] Eq. 14"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.yaw.rho" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="rho_psi: workspace weight multiplying W_psi1, W_psi2 in J_psi, [P] Eq. 14 (undefined in [P])"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.yaw.gain.delta" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="G_delta_psi: steepest-descent gain of the yaw scale delta_psi, [P] Eq. 15 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.yaw.initial.delta" causality="parameter" variability="fixed" unit="1" start="0.0223068" min="0" max="1"
        description="P_psi: initial value of delta_psi and its reference in J_psi, [P] Eq. 14"
        source="tuned: cargo xtask tune --algorithm adaptive --budget 840, then --preset (its result) --budget 330, default 6-DOF envelope, scenario library (docs/assessment.md, How the defaults were obtained); was 1.0 ([P] values: presets/paper.ssv)"/>
  <!-- Heave mode, [P] Eqs 16-18 with the errata of docs/algorithms.md 9.5 (a_I^z in Eq. 16, lambda_z in Eq. 17). -->
  <Boolean name="adaptive.z.tiltCoupling" causality="parameter" variability="fixed" start="false"
        description="Drive the heave mode with the inertial a_I^z = (L_IS(beta_S) f_A)_z + g as [P] Eq. 16 does, so that the tilt modes alone move heave; false: the vehicle's own vertical specific force motion part f_A,z + g"
        source="[P] Eq. 16 (true); false is our structural fix (issue 12)"/>
  <Real name="adaptive.z.k1" causality="parameter" variability="fixed" unit="1/s3" start="0.0" min="0"
        description="k_z1: feedback of the heave-position integral, S''_z = lambda_z a_I^z - k_z1 int(S_z) - k_z2 S_z - k_z3 S'_z, [P] Eq. 16"
        source="docs/algorithms.md §3.3 and §9.2, reproduces [P] Table 5 heave (inference)"/>
  <Real name="adaptive.z.k2" causality="parameter" variability="fixed" unit="1/s2" start="1.0" min="0"
        description="k_z2: feedback of the heave position, [P] Eq. 16"
        source="docs/algorithms.md §3.3 and §9.2 (inference)"/>
  <Real name="adaptive.z.k3" causality="parameter" variability="fixed" unit="1/s" start="1.5" min="0"
        description="k_z3: feedback of the heave velocity, [P] Eq. 16"
        source="docs/algorithms.md §3.3 and §9.2 (inference)"/>
  <Real name="adaptive.z.w1" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_z1: weight of the heave velocity squared in J_z (times rho_z), [P] Eq. 17 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.z.w2" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_z2: weight of the heave position squared in J_z (times rho_z), [P] Eq. 17 (SI value)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.z.w3" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="W_z3: weight of (lambda_z - P_z)^2 in J_z, [P] Eq. 17 (read lambda_z for delta_z)"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.z.rho" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="rho_z: workspace weight multiplying W_z1, W_z2 in J_z, [P] Eq. 17 (undefined in [P])"
        source="calibration, docs/algorithms.md §3.3 (inference)"/>
  <Real name="adaptive.z.gain.lambda" causality="parameter" variability="tunable" unit="1" start="0.0" min="0"
        description="G_lambda_z: steepest-descent gain of the heave scale lambda_z, [P] Eq. 18 (0: lambda_z frozen at P_z)"
        source="docs/algorithms.md §3.3 and §9.2 (inference)"/>
  <Real name="adaptive.z.initial.lambda" causality="parameter" variability="fixed" unit="1" start="0.35" min="0"
        description="P_z: initial value of lambda_z and its reference in J_z, [P] Eq. 17"
        source="tuned: cargo xtask tune --algorithm adaptive --budget 840, then --preset (its result) --budget 330, default 6-DOF envelope, scenario library (0.538796; docs/assessment.md, How the defaults were obtained), then lowered to 0.35 for flight (issue 23: the eVTOL flight's heave shaped 26.3 % of its steps, 19.8 % at 0.35; the car library's mean perceived error 1.202 to 1.214 m/s², its false cues unchanged); was 1.0 ([P] values: presets/paper.ssv)"/>
  <!-- Bounds and guards of the adaptation (docs/algorithms.md 3.1 and 10: clamp all adaptive parameters). -->
  <Real name="adaptive.bound.lambdaMax" causality="parameter" variability="tunable" unit="1" start="2.0" min="0"
        description="Upper bound of the translational scales lambda_x, lambda_y, lambda_z (lower bound 0)"
        source="calibration, docs/algorithms.md §3.1 and §10 (inference)"/>
  <Real name="adaptive.bound.gammaMax" causality="parameter" variability="tunable" unit="rad.s/m" start="5.0" min="0"
        description="Upper bound of the tilt gains gamma_x, gamma_y (lower bound 0); the deltas are bounded to [0, 1]"
        source="calibration, docs/algorithms.md §3.1 and §10 (inference)"/>
  <Real name="adaptive.bound.sweepTime" causality="parameter" variability="tunable" unit="s" start="0.02" min="0"
        description="Shortest time in which an adaptive parameter may cross its whole range: |dp/dt| is clamped to (p_max - p_min)/sweepTime, a guard against blow-up under violent inputs"
        source="calibration, docs/algorithms.md §10 (inference); above the step4 adaptation rates"/>
  <Real name="adaptive.bound.tiltMax" causality="parameter" variability="tunable" unit="rad" start="1.0471975511965976" min="0" max="1.5"
        description="Largest simulator roll and pitch angle the adaptive washout commands (keeps the Euler rates far from the 90 deg singularity)"
        source="calibration, docs/algorithms.md §2.2 (inference)"/>
</Variables>
