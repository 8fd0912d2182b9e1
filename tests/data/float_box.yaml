# A box of half the water's density, 0.4 m wide and 0.2 m high, let go in
# a still tank 0.02 m above its floating draught (tests: float_archimedes;
# float_tilt turns it 5 degrees first). Dynamic boundaries, the
# predictor-corrector, artificial viscosity: Case8's scheme.
options:
  start: new
  kernel: wendland
  integrator: predictor_corrector
  density_filter: shepard
  filter_period: 30
  kernel_correction: none
  viscosity: artificial
  viscosity_value: 0.1
  vorticity: false
  eos: tait
  h_swl: 0.3
  sound_coef: 20.0
  boundary: dynamic
  dbc_period: 1
  h_coefficient: 0.92
  riemann: none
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
bodies:
  - type: square
    width: 0.4
    height: 0.2
    specific_weight: 0.5
    bottom_left: [0.4, 0.22]
    cog_shift: [0.0, 0.0]
    velocity: [0.0, 0.0]
    angle: 0.0
    omega: 0.0
    friction: 0.0
fluid:
  initial: fill
  correct_pressure: true
  regions:
    - {xmin: 0.01, xmax: 1.19, zmin: 0.01, zmax: 0.3}
time:
  end: 3.0
  output_interval: 0.05
  output_start: 0.0
  detailed_output: {interval: 0.0, start: 1.0, end: -1.0}
  dt: 0.0001
  variable_dt: true
  cfl: 0.2
