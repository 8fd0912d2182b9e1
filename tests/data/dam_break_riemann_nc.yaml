# A dam break in a 1.2 m x 0.6 m tank (a 0.4 m x 0.3 m column) under the
# non-conservative Riemann formulation (iRiemannSolver = 2): repulsive
# boundaries, the symplectic integrator, MUSCL with the beta-minmod limiter,
# laminar viscosity (tests: riemann_nc_*)
options:
  start: new
  kernel: quadratic
  integrator: symplectic
  density_filter: none
  kernel_correction: none
  viscosity: laminar
  viscosity_value: 1.0e-06
  vorticity: false
  eos: tait
  h_swl: 0.3
  sound_coef: 20.0
  boundary: repulsive
  wall_viscosity: 0.0
  h_coefficient: 0.92
  riemann: non_conservative
  tvd: true
  beta_lim: 1.3
  precision: double
domain:
  geometry: box
  lattice: simple_cubic
  length: 1.2
  height: 0.6
  dx: 0.01
  dz: 0.01
  slope: 0.0
  periodic: {x: false, y: false, z: false}
walls: []
obstacles: []
wavemakers: []
gates: []
bodies: []
fluid:
  initial: fill
  correct_pressure: true
  regions:
    - {xmin: 0.01, xmax: 0.4, zmin: 0.01, zmax: 0.3}
time:
  end: 0.3
  output_interval: 0.05
  output_start: 0.0
  detailed_output: {interval: 0.0, start: 1.0, end: -1.0}
  dt: 0.0001
  variable_dt: true
  cfl: 0.2
