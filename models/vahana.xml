<!-- tiltwing: longitudinal model of an Airbus A^3 Vahana-like tiltwing (paper, Table I).
     This file is the single source of truth for the aircraft: masses and inertias live in the
     bodies, aerodynamic coefficients and limits in <custom><numeric>. sim/aircraft_loader.h
     reads both into tiltwing::AircraftParams for the planner and the simulator.

     Frames: MuJoCo world x forward, z up (altitude), y to the left; the aircraft flies in the x-z plane.
     The aerodynamic forces are not computed by MuJoCo (density 0): sim/aero_callback.h applies the
     paper's law (9)-(12) at the site aero_centre through mjcb_passive.

     Mass layout: the fuselage's centre of mass, the wing's centre of mass, the tilt hinge and the
     pitch axis all coincide (the origin of body "fuselage"). Thrust and aerodynamic forces therefore
     act through the aircraft's centre of mass, as in the paper's point-mass model (1)-(3): the slide
     joints carry the centre of mass exactly, the translational dynamics decouple from pitch and tilt,
     and neither force makes a hinge moment, so J_w i_w'' = M holds (3). The fuselage's geometry hangs
     below the wing; its mass (cabin, batteries under the wing) is taken to be centred under the hinge. -->
<mujoco model="vahana">
  <compiler angle="radian" autolimits="true"/>
  <!-- Integrator and step. RK4 at 2 ms:
       - the forces come from callbacks that MuJoCo's implicit integrator cannot differentiate, and the
         dynamics are smooth (no contacts), so an explicit 4th-order method is the accurate choice;
       - measured on a 35 s transition with a 5 m/s gust against a 1 ms step, the trajectory differs by
         1.5e-11 m at 2 ms, 3.6e-9 m at 5 ms and 3.5e-8 m at 10 ms (tests/sim/simulator_test.cpp);
       - 2 ms keeps wide margins on the fastest modes, the pitch-hold loop below (poles at -8 rad/s) and
         the rotation of the lift vector with the velocity direction at low airspeed, divides the 10 ms
         controller and log periods, and still runs about 300x faster than real time (bench/sim_bench.cpp).
       Contacts are disabled: the ground is scenery (the aircraft flies through, no collision). -->
  <option timestep="0.002" gravity="0 0 -9.81" density="0" viscosity="0" integrator="RK4">
    <flag contact="disable"/>
  </option>

  <custom>
    <!-- air and wing: lift C_L = b1*alpha_e_deg + b0, drag C_D = a2*alpha_e_deg^2 + a1*alpha_e_deg + a0 -->
    <numeric name="aero_rho" data="1.225"/>
    <numeric name="aero_wing_area" data="8.93"/>
    <numeric name="aero_b0" data="0.43"/>
    <numeric name="aero_b1_per_deg" data="0.11"/>
    <numeric name="aero_a0" data="0.02"/>
    <numeric name="aero_a1_per_deg" data="0.004"/>
    <numeric name="aero_a2_per_deg2" data="7.6e-5"/>
    <!-- propellers: disk area of one propeller and their number -->
    <numeric name="prop_disk_area" data="2.83"/>
    <numeric name="prop_count" data="4"/>
    <!-- limits (Table I): thrust [N], tilt torque [N m], speed [m/s], acceleration [g], angles [deg] -->
    <numeric name="limit_thrust_max" data="8855"/>
    <numeric name="limit_torque" data="-50 50"/>
    <numeric name="limit_speed_max" data="40"/>
    <numeric name="limit_accel_g" data="-0.3 0.3"/>
    <numeric name="limit_alpha_deg" data="-90 90"/>
    <numeric name="limit_gamma_deg" data="-90 90"/>
    <numeric name="limit_iw_deg" data="0 100"/>
  </custom>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.72 0.92" rgb2="0.12 0.25 0.50"
             width="256" height="1536"/>
    <texture name="grass" type="2d" builtin="checker" rgb1="0.30 0.46 0.25" rgb2="0.26 0.40 0.22"
             width="512" height="512" mark="edge" markrgb="0.36 0.52 0.30"/>
    <material name="ground" texture="grass" texrepeat="50 50" texuniform="true" reflectance="0.05"/>
    <material name="body_paint" rgba="0.92 0.93 0.95 1" specular="0.6" shininess="0.6"/>
    <material name="canopy_glass" rgba="0.10 0.16 0.24 0.85" specular="1" shininess="0.9" reflectance="0.2"/>
    <material name="wing_paint" rgba="0.20 0.36 0.70 1" specular="0.5" shininess="0.5"/>
    <material name="nacelle_paint" rgba="0.25 0.25 0.28 1" specular="0.4"/>
    <material name="blade" rgba="0.08 0.08 0.08 1" specular="0.3"/>
  </asset>

  <worldbody>
    <light name="sun" directional="true" pos="0 0 100" dir="-0.3 0.4 -1" diffuse="0.8 0.8 0.8"
           specular="0.2 0.2 0.2" castshadow="true"/>
    <light name="fill" directional="true" pos="0 0 100" dir="0.4 -0.6 -1" diffuse="0.3 0.3 0.3"
           specular="0 0 0" castshadow="false"/>
    <!-- the transition starts at altitude 0 (the plan's reference), 30 m above the ground -->
    <geom name="ground" type="plane" pos="0 0 -30" size="0 0 1" material="ground"/>

    <body name="fuselage" pos="0 0 0">
      <joint name="slide_x" type="slide" axis="1 0 0"/>
      <joint name="slide_z" type="slide" axis="0 0 1"/>
      <!-- pitch theta, positive nose up: rotation about -y takes +x towards +z -->
      <joint name="pitch" type="hinge" axis="0 -1 0"/>
      <!-- fuselage, cabin, batteries and tail: 552.2 kg (752.2 kg total with the wing).
           Pitch inertia 1500 kg m^2 ~ m L^2 / 12 for the 5.7 m Vahana fuselage taken as a uniform
           rod (radius of gyration 1.65 m); with the wing the aircraft's pitch inertia is 2600 kg m^2.
           It only sets the pitch-hold gains: with theta held near 0 it does not enter (1)-(3). -->
      <inertial pos="0 0 0" mass="552.2" diaginertia="400 1500 1600"/>
      <geom name="fuselage" type="capsule" fromto="-2.1 0 -0.65 1.9 0 -0.65" size="0.62"
            material="body_paint" mass="0"/>
      <geom name="canopy" type="ellipsoid" pos="1.35 0 -0.35" size="0.95 0.52 0.42"
            material="canopy_glass" mass="0"/>
      <geom name="tail_boom" type="capsule" fromto="-2.1 0 -0.55 -3.4 0 -0.30" size="0.22"
            material="body_paint" mass="0"/>
      <!-- horizontal tail with its elevator (the pitch-hold moment), and the fin -->
      <geom name="tail" type="box" pos="-3.35 0 -0.28" size="0.35 1.4 0.04" material="wing_paint" mass="0"/>
      <geom name="fin" type="box" pos="-3.35 0 0.30" size="0.40 0.04 0.60" euler="0 -0.35 0"
            material="wing_paint" mass="0"/>
      <geom name="skid_left" type="capsule" fromto="-1.3 0.75 -1.45 1.3 0.75 -1.45" size="0.05"
            material="nacelle_paint" mass="0"/>
      <geom name="skid_right" type="capsule" fromto="-1.3 -0.75 -1.45 1.3 -0.75 -1.45" size="0.05"
            material="nacelle_paint" mass="0"/>
      <geom name="strut_left" type="capsule" fromto="0 0.4 -1.1 0 0.75 -1.45" size="0.04"
            material="nacelle_paint" mass="0"/>
      <geom name="strut_right" type="capsule" fromto="0 -0.4 -1.1 0 -0.75 -1.45" size="0.04"
            material="nacelle_paint" mass="0"/>

      <body name="wing" pos="0 0 0">
        <!-- tiltwing angle i_w, positive up: i_w = 90 deg points the propeller axis up -->
        <joint name="tilt" type="hinge" axis="0 -1 0" range="0 1.745329"/>
        <!-- wing with motors and propellers, 200 kg; J_w = 1100 kg m^2 about the hinge (Table I) -->
        <inertial pos="0 0 0" mass="200" diaginertia="600 1100 1500"/>
        <!-- S = 8.93 m^2: 7.0 m span x 1.276 m chord, hinge at mid-chord -->
        <geom name="wing" type="box" size="0.638 3.5 0.07" material="wing_paint" mass="0"/>
        <!-- four nacelles on the leading edge; propellers of radius 0.95 m (A = 2.83 m^2 each) on
             their noses, 2.1 m apart so the disks clear. Each prop is one two-blade geom, fixed to
             the wing: the renderer spins it about the nacelle axis (the wing's x axis). -->
        <geom name="nacelle_0" type="capsule" fromto="-0.3 3.15 0 1.05 3.15 0" size="0.13" material="nacelle_paint" mass="0"/>
        <geom name="nacelle_1" type="capsule" fromto="-0.3 1.05 0 1.05 1.05 0" size="0.13" material="nacelle_paint" mass="0"/>
        <geom name="nacelle_2" type="capsule" fromto="-0.3 -1.05 0 1.05 -1.05 0" size="0.13" material="nacelle_paint" mass="0"/>
        <geom name="nacelle_3" type="capsule" fromto="-0.3 -3.15 0 1.05 -3.15 0" size="0.13" material="nacelle_paint" mass="0"/>
        <geom name="prop_0" type="box" pos="1.20 3.15 0" size="0.025 0.95 0.07" euler="0.3 0 0" material="blade" mass="0"/>
        <geom name="prop_1" type="box" pos="1.20 1.05 0" size="0.025 0.95 0.07" euler="1.1 0 0" material="blade" mass="0"/>
        <geom name="prop_2" type="box" pos="1.20 -1.05 0" size="0.025 0.95 0.07" euler="-0.5 0 0" material="blade" mass="0"/>
        <geom name="prop_3" type="box" pos="1.20 -3.15 0" size="0.025 0.95 0.07" euler="0.7 0 0" material="blade" mass="0"/>
        <!-- propeller axis (site z): the wing's chord line, forward -->
        <site name="thrust_site" pos="0 0 0" zaxis="1 0 0"/>
        <!-- the aerodynamic forces act here; on the hinge, so they make no hinge moment (3) -->
        <site name="aero_centre" pos="0 0 0"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- thrust T of the four propellers together, along the propeller axis, 0..T_bar (Table I) -->
    <motor name="thrust" site="thrust_site" gear="0 0 1 0 0 0" ctrlrange="0 8855"/>
    <!-- tilt torque M on the wing hinge (wing relative to fuselage), M_lo..M_hi (Table I) -->
    <motor name="tilt_torque" joint="tilt" ctrlrange="-50 50"/>
    <!-- pitch (elevator) moment with its attitude-hold loop, theta* = 0 as in the paper:
         moment = ctrl - kp theta - kd theta_dot. kp = I_f w^2 and kd = 2 zeta w I_f with I_f = 1500,
         w = 8 rad/s, zeta = 1 (pitch poles at -8 rad/s). ctrl is the feedforward the simulator sets
         equal to the applied tilt torque M, cancelling the hinge reaction on the fuselage, so theta
         stays at 0 and (3) holds exactly. The force range is the elevator's authority. -->
    <general name="pitch_hold" joint="pitch" gaintype="fixed" gainprm="1" biastype="affine"
             biasprm="0 -96000 -24000" ctrlrange="-100 100" forcerange="-5000 5000"/>
  </actuator>
</mujoco>
