<?xml version="1.0" encoding="UTF-8"?>
<!-- Classical washout (docs/algorithms.md §2, [P] §2.1). The tilt-rate limit is the shared
     `tilt.rateLimit` of 00-interface.xml. -->
<Variables>
  <!-- Scaling and limiting of the inputs (docs/algorithms.md §2.5). Specific force: only the motion
       part f − [0, 0, −g] is scaled, so the level-at-rest trim passes unchanged. -->
  <Integer name="classical.scaling.specificForce.shape" causality="parameter" variability="tunable" start="1" min="1" max="2"
        description="Shape of the specific-force scaling: 1 = linear clamp(K*u, +-limit); 2 = odd cubic K*u - K*u^3/(3*u_max^2) reaching limit with zero slope at u_max = 1.5*limit/K, saturated beyond"
        source="docs/algorithms.md 2.5 (Telban, Cardullo and Kelly cubic); default linear, calibration 9.1"/>
  <Real name="classical.scaling.specificForce.x.gain" causality="parameter" variability="tunable" unit="1" start="0.35" min="0"
        description="Scale factor K on the motion part of the specific force along vehicle x"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 1"/>
  <Real name="classical.scaling.specificForce.y.gain" causality="parameter" variability="tunable" unit="1" start="0.25" min="0"
        description="Scale factor K on the motion part of the specific force along vehicle y"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 1"/>
  <Real name="classical.scaling.specificForce.z.gain" causality="parameter" variability="tunable" unit="1" start="0.5" min="0"
        description="Scale factor K on the motion part of the specific force along vehicle z (the -g trim is not scaled)"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 1"/>
  <Real name="classical.scaling.specificForce.x.limit" causality="parameter" variability="tunable" unit="m/s2" start="0.9" min="1e-06"
        description="Limit of the scaled specific-force motion along vehicle x"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 1000"/>
  <Real name="classical.scaling.specificForce.y.limit" causality="parameter" variability="tunable" unit="m/s2" start="1.0" min="1e-06"
        description="Limit of the scaled specific-force motion along vehicle y"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 1000"/>
  <Real name="classical.scaling.specificForce.z.limit" causality="parameter" variability="tunable" unit="m/s2" start="1000" min="1e-06"
        description="Limit of the scaled specific-force motion along vehicle z"
        source="calibration: wide open by default (docs/algorithms.md 9.1)"/>
  <Integer name="classical.scaling.angularRate.shape" causality="parameter" variability="tunable" start="1" min="1" max="2"
        description="Shape of the angular-rate scaling: 1 = linear clamp(K*u, +-limit); 2 = odd cubic reaching limit with zero slope at u_max = 1.5*limit/K"
        source="docs/algorithms.md 2.5; default linear, calibration 9.1"/>
  <Real name="classical.scaling.angularRate.roll.gain" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="Scale factor K on the vehicle roll rate (body x)"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 1"/>
  <Real name="classical.scaling.angularRate.pitch.gain" causality="parameter" variability="tunable" unit="1" start="1.0" min="0"
        description="Scale factor K on the vehicle pitch rate (body y)"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 1"/>
  <Real name="classical.scaling.angularRate.yaw.gain" causality="parameter" variability="tunable" unit="1" start="0.03" min="0"
        description="Scale factor K on the vehicle yaw rate (body z)"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 1"/>
  <Real name="classical.scaling.angularRate.roll.limit" causality="parameter" variability="tunable" unit="rad/s" start="1000" min="1e-06"
        description="Limit of the scaled roll rate"
        source="calibration: wide open by default (docs/algorithms.md 9.1)"/>
  <Real name="classical.scaling.angularRate.pitch.limit" causality="parameter" variability="tunable" unit="rad/s" start="1000" min="1e-06"
        description="Limit of the scaled pitch rate"
        source="calibration: wide open by default (docs/algorithms.md 9.1)"/>
  <Real name="classical.scaling.angularRate.yaw.limit" causality="parameter" variability="tunable" unit="rad/s" start="1000" min="1e-06"
        description="Limit of the scaled yaw rate"
        source="calibration: wide open by default (docs/algorithms.md 9.1)"/>
  <!-- Translational channel: HP_TR = s^2/(s^2 + 2 zeta omega s + omega^2) [P] Eq. 2, optionally
       times s/(s + omegaB). -->
  <Real name="classical.translation.zeta" causality="parameter" variability="tunable" unit="1" start="1.0" min="1e-06"
        description="Damping of the translational high-pass HP_TR (all axes)"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 0.75"/>
  <Real name="classical.translation.omega" causality="parameter" variability="tunable" unit="rad/s" start="0.8" min="1e-06"
        description="Natural frequency of the translational high-pass HP_TR (all axes)"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 1"/>
  <Boolean name="classical.translation.thirdOrder" causality="parameter" variability="fixed" start="true"
        description="Multiply HP_TR by s/(s + classical.translation.omegaB) so that a sustained acceleration returns the platform to its neutral position"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was false"/>
  <Boolean name="classical.fitToEnvelope" causality="parameter" variability="fixed" start="true"
        description="Scale the cues to the envelope in force: the translational input per axis by min(1, L/L_ref), the tilt and roll/pitch rates by min(1, L_roll/30 deg, L_pitch/30 deg), the yaw rate by min(1, L_yaw/30 deg), L_ref the default 6-DOF limits (1 m, 1 m, 0.5 m, 30 deg)"
        source="our rule (issue 12): the defaults are tuned on the default envelope"/>
  <Boolean name="classical.heave.tiltCoupling" causality="parameter" variability="fixed" start="false"
        description="Drive heave with the z component of L_IS(beta_S) f_AS + g_I as [P] does, so that the tilt coordination alone moves heave (a sustained 4 m/s2 pulls it down 0.8 m); false: heave follows the vehicle's own vertical specific force only"
        source="[P] Fig. 2 (true); false is our structural fix (issue 12)"/>
  <Real name="classical.translation.omegaB" causality="parameter" variability="tunable" unit="rad/s" start="0.2" min="1e-06"
        description="Break frequency of the optional third-order term s/(s + omegaB) of HP_TR"
        source="inference, 0.1 to 0.5 rad/s typical (docs/algorithms.md 2.4)"/>
  <!-- Tilt coordination: LP = omega^2/(s^2 + 2 zeta omega s + omega^2) [P] Eq. 3 on f_x, f_y. -->
  <Real name="classical.tilt.zeta" causality="parameter" variability="tunable" unit="1" start="1.0" min="1e-06"
        description="Damping of the tilt-coordination low-pass LP (x and y)"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 0.75"/>
  <Real name="classical.tilt.omega" causality="parameter" variability="tunable" unit="rad/s" start="0.6" min="1e-06"
        description="Natural frequency of the tilt-coordination low-pass LP (x and y)"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 1"/>
  <Integer name="classical.tilt.law" causality="parameter" variability="fixed" start="1" min="1" max="3"
        description="Tilt from the low-passed specific force: 1 = small angle (theta = f_x/g, phi = -f_y/g); 2 = asin (theta = asin(f_x/g), phi = -asin(f_y/(g cos theta))); 3 = atan of [P] Eq. 4 (theta = atan(f_x/g), phi = -atan(f_y/g))"
        source="docs/algorithms.md 1 and 9.1: small angle reproduces [P] Table 5 (calibration)"/>
  <!-- Rotational channel: HP_RO = s/(s + omega) [P] Eq. 5. -->
  <Real name="classical.rotation.omega" causality="parameter" variability="tunable" unit="rad/s" start="0.5" min="1e-06"
        description="Break frequency of the rotational high-pass HP_RO (roll, pitch and yaw Euler rates)"
        source="tuned on the scenario library, default 6-DOF envelope, FD301 and halved envelope (manual search with tools/assess, issue 12; [P]: see presets); was 1"/>
</Variables>
