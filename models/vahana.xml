<!-- tiltwing: longitudinal model of an Airbus A^3 Vahana-like tiltwing (paper, Table I).
     This file is the single source of truth for the aircraft: masses and inertias live in the
     bodies, aerodynamic coefficients and limits in <custom><numeric>. sim/aircraft_loader.h
     reads both into tiltwing::AircraftParams for the planner and the simulator. -->
<mujoco model="vahana">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" gravity="0 0 -9.81" density="0" viscosity="0" integrator="RK4"/>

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

  <worldbody>
    <body name="fuselage" pos="0 0 0">
      <joint name="slide_x" type="slide" axis="1 0 0"/>
      <joint name="slide_z" type="slide" axis="0 0 1"/>
      <!-- pitch theta, positive nose up: rotation about -y takes +x towards +z -->
      <joint name="pitch" type="hinge" axis="0 -1 0"/>
      <!-- fuselage 552.2 kg; pitch inertia 1500 kg m^2 ~ m L^2/12 for a 5.7 m fuselage -->
      <inertial pos="0 0 0" mass="552.2" diaginertia="400 1500 1600"/>
      <geom name="fuselage" type="capsule" fromto="-2.8 0 0 2.8 0 0" size="0.6" contype="0" conaffinity="0" mass="0"/>
      <body name="wing" pos="0 0 0.5">
        <!-- tiltwing angle i_w, positive up: i_w = 90 deg points the propeller axis up -->
        <joint name="tilt" type="hinge" axis="0 -1 0" range="0 1.745329"/>
        <!-- wing with motors and propellers, 200 kg; J_w = 1100 kg m^2 about the hinge (Table I) -->
        <inertial pos="0 0 0" mass="200" diaginertia="600 1100 1500"/>
        <geom name="wing" type="box" size="0.5 3.0 0.06" contype="0" conaffinity="0" mass="0"/>
        <site name="thrust_site" pos="0 0 0" zaxis="1 0 0"/>
        <site name="aero_centre" pos="0 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
