<?xml version="1.0" encoding="UTF-8"?>
<!--
  Optimal (linear-quadratic) washout, docs/algorithms.md 4 and src/washout/optimal.rs. Every
  parameter here shapes the Riccati design solved in fmi2ExitInitializationMode, so all are
  fixed. Weights are dimensionless multipliers of the squared SI quantities named in each
  description; perception errors are in multiples of the perception threshold.
-->
<Variables>
  <!-- Optimal washout, pitch/surge channel: LQ weights of J = E int(e'Qe + xd'Rd xd + uS'R uS) dt, [P] Eq. 30. Every one shapes the Riccati design: fixed. -->
  <Real name="optimal.pitch.Q.canal" causality="parameter" variability="fixed" unit="1" start="5" min="0"
        description="Weight Q on the squared pitch canal perception error (threshold multiples)"
        source="calibration, docs/algorithms.md 4.3 and 9.3 (inference)"/>
  <Real name="optimal.pitch.Q.otolith" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Weight Q on the squared surge (x) otolith perception error (threshold multiples)"
        source="calibration, docs/algorithms.md 4.3 and 9.3 (inference)"/>
  <Real name="optimal.pitch.R.tiltRate" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Weight R on the squared platform pitch rate (rad/s)^2"
        source="calibration, docs/algorithms.md 4.3 and 9.3 (inference)"/>
  <Real name="optimal.pitch.R.acceleration" causality="parameter" variability="fixed" unit="1" start="3" min="0"
        description="Weight R on the squared platform surge (x) acceleration (m/s2)^2"
        source="calibration, docs/algorithms.md 4.3 and 9.3 (inference)"/>
  <Real name="optimal.pitch.Rd.integral" causality="parameter" variability="fixed" unit="1" start="0.1" min="0"
        description="Weight R_d on the squared time integral of the platform surge (x) position (m.s)^2"
        source="calibration, docs/algorithms.md 4.3 and 9.3 (inference)"/>
  <Real name="optimal.pitch.Rd.position" causality="parameter" variability="fixed" unit="1" start="3" min="0"
        description="Weight R_d on the squared platform surge (x) position (m)^2"
        source="calibration, docs/algorithms.md 4.3 and 9.3 (inference)"/>
  <Real name="optimal.pitch.Rd.velocity" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Weight R_d on the squared platform surge (x) velocity (m/s)^2"
        source="calibration, docs/algorithms.md 4.3 and 9.3 (inference)"/>
  <Real name="optimal.pitch.gamma.tiltRate" causality="parameter" variability="fixed" unit="1/s" start="0.3" min="0"
        description="Break frequency gamma_1 of the input-noise filter of the vehicle pitch rate, [P] Eq. 26"
        source="calibration, docs/algorithms.md 4.3 and 9.3 (inference)"/>
  <Real name="optimal.pitch.gamma.acceleration" causality="parameter" variability="fixed" unit="1/s" start="0.3" min="0"
        description="Break frequency gamma_2 of the input-noise filter of the vehicle surge (x) specific force, [P] Eq. 26"
        source="calibration, docs/algorithms.md 4.3 and 9.3 (inference)"/>
  <!-- pitch/surge: semicircular canal, [P] Eq. 19 and Table 4 (Pitch/Surge column), docs/algorithms.md 4.1. -->
  <Real name="optimal.pitch.canal.threshold" causality="parameter" variability="fixed" unit="rad/s" start="0.03490658503988659" min="0"
        description="Perception threshold of the pitch canal; the canal gain is G_SCC = 1/threshold = 28.6479 per rad/s"
        source="[P] Table 4: 2 deg/s, G_SCC = 28.6479 (docs/algorithms.md 4.1)"/>
  <Real name="optimal.pitch.canal.tau1" causality="parameter" variability="fixed" unit="s" start="5.73" min="0"
        description="Long (cupula) time constant tau_1 of the pitch canal"
        source="[P] Table 4: 5.73 (the Pitch/Surge column's 5.37 is a typo, docs/algorithms.md 9.5)"/>
  <Real name="optimal.pitch.canal.tau2" causality="parameter" variability="fixed" unit="s" start="0.005" min="0"
        description="Short time constant tau_2 of the pitch canal"
        source="[P] Table 4"/>
  <Real name="optimal.pitch.canal.tauAdaptation" causality="parameter" variability="fixed" unit="s" start="80" min="0"
        description="Adaptation time constant tau_a of the pitch canal"
        source="[P] Table 4"/>
  <Real name="optimal.pitch.canal.tauLead" causality="parameter" variability="fixed" unit="s" start="0.06" min="0"
        description="Lead (rate-sensitivity) time constant tau_L of the pitch canal"
        source="[P] Table 4"/>
  <!-- pitch/surge: otolith, [P] Eq. 20 and Table 4 (Pitch/Surge column) in the Telban-Cardullo form K (s + A_0) B_1/((s + B_0)(s + B_1)), docs/algorithms.md 4.1. -->
  <Real name="optimal.pitch.otolith.gain" causality="parameter" variability="fixed" unit="s2/m" start="4.71" min="0"
        description="Mid-band gain K = G_OTO/B_1 of the surge (x) otolith, per m/s2 (0.8/threshold, threshold 0.17 m/s2)"
        source="[P] Table 4: G_OTO = 4.71*B_1 (docs/algorithms.md 4.1)"/>
  <Real name="optimal.pitch.otolith.kPrime" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Factor K'_OTO of the surge (x) otolith gain (multiplies the gain)"
        source="[P] Table 4 prints 0.0032, which makes the otolith error negligible and the design produce no motion; set to 1 (inference, docs/algorithms.md 4.1)"/>
  <Real name="optimal.pitch.otolith.a0" causality="parameter" variability="fixed" unit="1/s" start="0.1" min="0"
        description="Zero A_0 of the surge (x) otolith (10 s lead)"
        source="[P] Table 4"/>
  <Real name="optimal.pitch.otolith.b0" causality="parameter" variability="fixed" unit="1/s" start="0.2" min="0"
        description="Slow pole B_0 of the surge (x) otolith (5 s)"
        source="[P] Table 4"/>
  <Real name="optimal.pitch.otolith.b1" causality="parameter" variability="fixed" unit="1/s" start="62.5" min="0"
        description="Fast pole B_1 of the surge (x) otolith (0.016 s)"
        source="[P] Table 4"/>
  <!-- Optimal washout, roll/sway channel: LQ weights of J = E int(e'Qe + xd'Rd xd + uS'R uS) dt, [P] Eq. 30. Every one shapes the Riccati design: fixed. -->
  <Real name="optimal.roll.Q.canal" causality="parameter" variability="fixed" unit="1" start="5" min="0"
        description="Weight Q on the squared roll canal perception error (threshold multiples)"
        source="calibration: the pitch/surge value of docs/algorithms.md 4.3 (inference)"/>
  <Real name="optimal.roll.Q.otolith" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Weight Q on the squared sway (y) otolith perception error (threshold multiples)"
        source="calibration: the pitch/surge value of docs/algorithms.md 4.3 (inference)"/>
  <Real name="optimal.roll.R.tiltRate" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Weight R on the squared platform roll rate (rad/s)^2"
        source="calibration: the pitch/surge value of docs/algorithms.md 4.3 (inference)"/>
  <Real name="optimal.roll.R.acceleration" causality="parameter" variability="fixed" unit="1" start="3" min="0"
        description="Weight R on the squared platform sway (y) acceleration (m/s2)^2"
        source="calibration: the pitch/surge value of docs/algorithms.md 4.3 (inference)"/>
  <Real name="optimal.roll.Rd.integral" causality="parameter" variability="fixed" unit="1" start="0.1" min="0"
        description="Weight R_d on the squared time integral of the platform sway (y) position (m.s)^2"
        source="calibration: the pitch/surge value of docs/algorithms.md 4.3 (inference)"/>
  <Real name="optimal.roll.Rd.position" causality="parameter" variability="fixed" unit="1" start="3" min="0"
        description="Weight R_d on the squared platform sway (y) position (m)^2"
        source="calibration: the pitch/surge value of docs/algorithms.md 4.3 (inference)"/>
  <Real name="optimal.roll.Rd.velocity" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Weight R_d on the squared platform sway (y) velocity (m/s)^2"
        source="calibration: the pitch/surge value of docs/algorithms.md 4.3 (inference)"/>
  <Real name="optimal.roll.gamma.tiltRate" causality="parameter" variability="fixed" unit="1/s" start="0.3" min="0"
        description="Break frequency gamma_1 of the input-noise filter of the vehicle roll rate, [P] Eq. 26"
        source="calibration: the pitch/surge value of docs/algorithms.md 4.3 (inference)"/>
  <Real name="optimal.roll.gamma.acceleration" causality="parameter" variability="fixed" unit="1/s" start="0.3" min="0"
        description="Break frequency gamma_2 of the input-noise filter of the vehicle sway (y) specific force, [P] Eq. 26"
        source="calibration: the pitch/surge value of docs/algorithms.md 4.3 (inference)"/>
  <!-- roll/sway: semicircular canal, [P] Eq. 19 and Table 4 (Roll/Sway column), docs/algorithms.md 4.1. -->
  <Real name="optimal.roll.canal.threshold" causality="parameter" variability="fixed" unit="rad/s" start="0.03490658503988659" min="0"
        description="Perception threshold of the roll canal; the canal gain is G_SCC = 1/threshold = 28.6479 per rad/s"
        source="[P] Table 4: 2 deg/s, G_SCC = 28.6479 (docs/algorithms.md 4.1)"/>
  <Real name="optimal.roll.canal.tau1" causality="parameter" variability="fixed" unit="s" start="5.73" min="0"
        description="Long (cupula) time constant tau_1 of the roll canal"
        source="[P] Table 4"/>
  <Real name="optimal.roll.canal.tau2" causality="parameter" variability="fixed" unit="s" start="0.005" min="0"
        description="Short time constant tau_2 of the roll canal"
        source="[P] Table 4"/>
  <Real name="optimal.roll.canal.tauAdaptation" causality="parameter" variability="fixed" unit="s" start="80" min="0"
        description="Adaptation time constant tau_a of the roll canal"
        source="[P] Table 4"/>
  <Real name="optimal.roll.canal.tauLead" causality="parameter" variability="fixed" unit="s" start="0.06" min="0"
        description="Lead (rate-sensitivity) time constant tau_L of the roll canal"
        source="[P] Table 4"/>
  <!-- roll/sway: otolith, [P] Eq. 20 and Table 4 (Roll/Sway column) in the Telban-Cardullo form K (s + A_0) B_1/((s + B_0)(s + B_1)), docs/algorithms.md 4.1. -->
  <Real name="optimal.roll.otolith.gain" causality="parameter" variability="fixed" unit="s2/m" start="4.71" min="0"
        description="Mid-band gain K = G_OTO/B_1 of the sway (y) otolith, per m/s2 (0.8/threshold, threshold 0.17 m/s2)"
        source="[P] Table 4: G_OTO = 4.71*B_1 (docs/algorithms.md 4.1)"/>
  <Real name="optimal.roll.otolith.kPrime" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Factor K'_OTO of the sway (y) otolith gain (multiplies the gain)"
        source="[P] Table 4 prints 0.0032, which makes the otolith error negligible and the design produce no motion; set to 1 (inference, docs/algorithms.md 4.1)"/>
  <Real name="optimal.roll.otolith.a0" causality="parameter" variability="fixed" unit="1/s" start="0.1" min="0"
        description="Zero A_0 of the sway (y) otolith (10 s lead)"
        source="[P] Table 4"/>
  <Real name="optimal.roll.otolith.b0" causality="parameter" variability="fixed" unit="1/s" start="0.2" min="0"
        description="Slow pole B_0 of the sway (y) otolith (5 s)"
        source="[P] Table 4"/>
  <Real name="optimal.roll.otolith.b1" causality="parameter" variability="fixed" unit="1/s" start="62.5" min="0"
        description="Fast pole B_1 of the sway (y) otolith (0.016 s)"
        source="[P] Table 4"/>
  <!-- Optimal washout, yaw channel: canal only (docs/algorithms.md 4.2); motion states [int psi, psi]. Fixed: they shape the Riccati design. -->
  <Real name="optimal.yaw.Q.canal" causality="parameter" variability="fixed" unit="1" start="5" min="0"
        description="Weight Q on the squared yaw canal perception error (threshold multiples)"
        source="our choice by analogy with the pitch/surge calibration of docs/algorithms.md 4.3: the yaw channel (canal only) is not calibrated by [P] (inference)"/>
  <Real name="optimal.yaw.R.rate" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Weight R on the squared platform yaw rate (rad/s)^2"
        source="our choice by analogy with the pitch/surge calibration of docs/algorithms.md 4.3: the yaw channel (canal only) is not calibrated by [P] (inference)"/>
  <Real name="optimal.yaw.Rd.integral" causality="parameter" variability="fixed" unit="1" start="0.1" min="0"
        description="Weight R_d on the squared time integral of the platform yaw angle (rad.s)^2"
        source="our choice by analogy with the pitch/surge calibration of docs/algorithms.md 4.3: the yaw channel (canal only) is not calibrated by [P] (inference)"/>
  <Real name="optimal.yaw.Rd.angle" causality="parameter" variability="fixed" unit="1" start="3" min="0"
        description="Weight R_d on the squared platform yaw angle (rad)^2"
        source="our choice by analogy with the pitch/surge calibration of docs/algorithms.md 4.3: the yaw channel (canal only) is not calibrated by [P] (inference)"/>
  <Real name="optimal.yaw.gamma.rate" causality="parameter" variability="fixed" unit="1/s" start="0.3" min="0"
        description="Break frequency of the input-noise filter of the vehicle yaw rate, [P] Eq. 26"
        source="our choice by analogy with the pitch/surge calibration of docs/algorithms.md 4.3: the yaw channel (canal only) is not calibrated by [P] (inference)"/>
  <!-- Yaw: semicircular canal, [P] Eq. 19 and Table 4 (Yaw column). -->
  <Real name="optimal.yaw.canal.threshold" causality="parameter" variability="fixed" unit="rad/s" start="0.027925268031909273" min="0"
        description="Perception threshold of the yaw canal; the canal gain is G_SCC = 1/threshold = 35.8099 per rad/s"
        source="[P] Table 4: 1.6 deg/s, G_SCC = 35.8099 (docs/algorithms.md 4.1)"/>
  <Real name="optimal.yaw.canal.tau1" causality="parameter" variability="fixed" unit="s" start="5.73" min="0"
        description="Long (cupula) time constant tau_1 of the yaw canal"
        source="[P] Table 4"/>
  <Real name="optimal.yaw.canal.tau2" causality="parameter" variability="fixed" unit="s" start="0.005" min="0"
        description="Short time constant tau_2 of the yaw canal"
        source="[P] Table 4: 0.005 (the 0.05 printed is a typo, docs/algorithms.md 9.5)"/>
  <Real name="optimal.yaw.canal.tauAdaptation" causality="parameter" variability="fixed" unit="s" start="80" min="0"
        description="Adaptation time constant tau_a of the yaw canal"
        source="[P] Table 4"/>
  <Real name="optimal.yaw.canal.tauLead" causality="parameter" variability="fixed" unit="s" start="0.06" min="0"
        description="Lead (rate-sensitivity) time constant tau_L of the yaw canal"
        source="[P] Table 4"/>
  <!-- Optimal washout, heave channel: otolith only, a 1-axis LQ of our own (docs/algorithms.md 9.3: the paper's heave form is unknown); motion states [int z, z, z']. Fixed. -->
  <Real name="optimal.heave.Q.otolith" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Weight Q on the squared heave otolith perception error (threshold multiples)"
        source="our design: [P] does not give the heave form (docs/algorithms.md 9.3); a 1-axis LQ on the heave otolith with the pitch/surge weights (inference)"/>
  <Real name="optimal.heave.R.acceleration" causality="parameter" variability="fixed" unit="1" start="3" min="0"
        description="Weight R on the squared platform heave acceleration (m/s2)^2"
        source="our design: [P] does not give the heave form (docs/algorithms.md 9.3); a 1-axis LQ on the heave otolith with the pitch/surge weights (inference)"/>
  <Real name="optimal.heave.Rd.integral" causality="parameter" variability="fixed" unit="1" start="0.1" min="0"
        description="Weight R_d on the squared time integral of the platform heave position (m.s)^2"
        source="our design: [P] does not give the heave form (docs/algorithms.md 9.3); a 1-axis LQ on the heave otolith with the pitch/surge weights (inference)"/>
  <Real name="optimal.heave.Rd.position" causality="parameter" variability="fixed" unit="1" start="3" min="0"
        description="Weight R_d on the squared platform heave position (m)^2"
        source="our design: [P] does not give the heave form (docs/algorithms.md 9.3); a 1-axis LQ on the heave otolith with the pitch/surge weights (inference)"/>
  <Real name="optimal.heave.Rd.velocity" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Weight R_d on the squared platform heave velocity (m/s)^2"
        source="our design: [P] does not give the heave form (docs/algorithms.md 9.3); a 1-axis LQ on the heave otolith with the pitch/surge weights (inference)"/>
  <Real name="optimal.heave.gamma.acceleration" causality="parameter" variability="fixed" unit="1/s" start="0.3" min="0"
        description="Break frequency of the input-noise filter of the vehicle heave specific force, [P] Eq. 26"
        source="our design: [P] does not give the heave form (docs/algorithms.md 9.3); a 1-axis LQ on the heave otolith with the pitch/surge weights (inference)"/>
  <!-- Heave: otolith, [P] Eq. 20 and Table 4 (Heave column). -->
  <Real name="optimal.heave.otolith.gain" causality="parameter" variability="fixed" unit="s2/m" start="2.8571" min="0"
        description="Mid-band gain K of the heave otolith, per m/s2 (0.8/threshold, threshold 0.28 m/s2)"
        source="[P] Table 4: G_OTO = 2.8571, read as the mid-band gain (docs/algorithms.md 4.1)"/>
  <Real name="optimal.heave.otolith.kPrime" causality="parameter" variability="fixed" unit="1" start="1" min="0"
        description="Factor K'_OTO of the heave otolith gain (multiplies the gain)"
        source="[P] Table 4 prints 0.0032; set to 1 as for surge (inference, docs/algorithms.md 4.1)"/>
  <Real name="optimal.heave.otolith.a0" causality="parameter" variability="fixed" unit="1/s" start="0.1" min="0"
        description="Zero A_0 of the heave otolith"
        source="[P] Table 4"/>
  <Real name="optimal.heave.otolith.b0" causality="parameter" variability="fixed" unit="1/s" start="0.2" min="0"
        description="Slow pole B_0 of the heave otolith"
        source="[P] Table 4"/>
  <Real name="optimal.heave.otolith.b1" causality="parameter" variability="fixed" unit="1/s" start="62.5" min="0"
        description="Fast pole B_1 of the heave otolith"
        source="inference: [P] Table 4 gives no B_1 for heave; the surge value 62.5 (docs/algorithms.md 4.1)"/>
</Variables>
