<?xml version="1.0" encoding="UTF-8"?>
<!--
  The CNS observer (Merfeld-type sensory-conflict model, docs/algorithms.md 5) and the head point
  for the simulator-side perception (docs/algorithms.md 6). Defaults: the Merfeld-lab set of Rader,
  Oman and Merfeld 2009, Table 4. The MIT "Observer" (Newman 2009) set is given in each
  description as the alternative: K_omega 8, K_f 4, K_fomega 8, K_a -4, 2 Hz sensor low-passes.
  cns.targetDistance is declared in 00-interface.xml.
-->
<Variables>
  <!-- Semicircular canals: physical s^2/((s+1/tau_d)(s+1/tau_a)), internal model s/(s+1/tau_hat). -->
  <Real name="cns.canal.timeConstant" causality="parameter" variability="fixed" unit="s"
        start="5.7" min="0.01"
        description="Canal cupula time constant tau_d of the physical canal model s^2/((s+1/tau_d)(s+1/tau_a)) (Observer set: 5.7)"
        source="Rader, Oman and Merfeld 2009 Table 4; [P] Eq. 39 (docs/algorithms.md 5.2)"/>
  <Real name="cns.canal.adaptationTimeConstant" causality="parameter" variability="fixed" unit="s"
        start="80" min="0.01"
        description="Canal adaptation time constant tau_a of the physical canal model (Observer set: 80)"
        source="Rader, Oman and Merfeld 2009 Table 4; [P] Eq. 39 (docs/algorithms.md 5.2)"/>
  <Real name="cns.canal.internalTimeConstant" causality="parameter" variability="fixed" unit="s"
        start="5.7" min="0.01"
        description="Time constant tau_hat of the internal canal model s/(s+1/tau_hat) (Observer set: 5.7, tau_hat = tau_d)"
        source="Rader, Oman and Merfeld 2009 Table 4; [P] Eq. 40 (docs/algorithms.md 5.1)"/>
  <Real name="cns.canal.lowPassFrequency" causality="parameter" variability="fixed" unit="Hz"
        start="0" min="0" max="20"
        description="Corner frequency of an optional first-order low-pass on the physical canal signal; 0 = off as in [P] Eq. 39 (Observer set: 2)"
        source="[P] Eq. 39 (none); Observer code f_scc = 2 Hz (docs/algorithms.md 5.2)"/>
  <!-- Otoliths: unity (optional low-pass), the same model on the internal side. -->
  <Real name="cns.otolith.lowPassFrequency" causality="parameter" variability="fixed" unit="Hz"
        start="0" min="0" max="20"
        description="Corner frequency of an optional first-order low-pass on the otolith signal, physical and internal model alike; 0 = off (unity otolith as in [P] and Merfeld) (Observer set: 2)"
        source="[P] 3 (unity graviceptor); Observer code f_oto = 2 Hz (docs/algorithms.md 5.2)"/>
  <!-- Feedback gains of the sensory-conflict signals. -->
  <Real name="cns.gain.omega" causality="parameter" variability="tunable" unit="1"
        start="3" min="0" max="1000"
        description="K_omega, gain of the canal error e_omega on the estimated angular velocity (Observer set: 8)"
        source="Rader, Oman and Merfeld 2009 Table 4 (docs/algorithms.md 5.2)"/>
  <Real name="cns.gain.f" causality="parameter" variability="tunable" unit="1/s"
        start="2" min="0" max="1000"
        description="K_f, gain of the GIF direction error e_f (rad) on the rotation of the estimated gravity (Observer set: 4)"
        source="Rader, Oman and Merfeld 2009 Table 4 (docs/algorithms.md 5.2)"/>
  <Real name="cns.gain.fOmega" causality="parameter" variability="tunable" unit="1/s"
        start="2" min="0" max="1000"
        description="K_fomega, gain of the GIF direction error e_f (rad) on the estimated angular velocity (Observer set: 8)"
        source="Rader, Oman and Merfeld 2009 Table 4 (docs/algorithms.md 5.2)"/>
  <Real name="cns.gain.a" causality="parameter" variability="tunable" unit="1"
        start="-2" min="-1000" max="0"
        description="K_a, gain of the otolith error e_a on the estimated acceleration, a_hat = K_a e_a; must be negative or 0 (Observer set: -4; the fitted RunObserver.m uses -0.5)"
        source="Rader, Oman and Merfeld 2009 Table 4 (docs/algorithms.md 5.2)"/>
  <!-- Vestibulo-ocular reflex. -->
  <Real name="cns.vor.velocityTimeConstant" causality="parameter" variability="tunable" unit="s"
        start="0.1" min="0.001"
        description="Time constant tau_v of the leaky integration of the estimated acceleration into the velocity of the translational VOR"
        source="[P] 3, 0.1 s (docs/algorithms.md 5.3)"/>
  <Real name="cns.vor.translationalGain" causality="parameter" variability="tunable" unit="1"
        start="1" min="0" max="10"
        description="Gain of the translational VOR v_hat x p_hat; 1 as in [P], about 0.6 is the measured human compensation gain (Liao et al. 2009)"
        source="[P] 3 (gain 1); Liao et al. 2009 Ann NY Acad Sci 1164:68-75 for 0.6 (docs/algorithms.md 5.3)"/>
  <!-- Where the driver's head sits on the platform, for the simulator-side perception. -->
  <Real name="cns.headOffset.x" causality="parameter" variability="tunable" unit="m"
        start="0" min="-10" max="10"
        description="Driver head position relative to the platform motion reference point, along platform body x, in the axes chosen by frame"
        source="docs/algorithms.md 6 (r); 0 = head at the reference point"/>
  <Real name="cns.headOffset.y" causality="parameter" variability="tunable" unit="m"
        start="0" min="-10" max="10"
        description="Driver head position relative to the platform motion reference point, along platform body y, in the axes chosen by frame"
        source="docs/algorithms.md 6 (r); 0 = head at the reference point"/>
  <Real name="cns.headOffset.z" causality="parameter" variability="tunable" unit="m"
        start="0" min="-10" max="10"
        description="Driver head position relative to the platform motion reference point, along platform body z, in the axes chosen by frame"
        source="docs/algorithms.md 6 (r); 0 = head at the reference point"/>
</Variables>
