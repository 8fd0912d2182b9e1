# SPHysics case for sphgen, converted from Case4.txt by sphgen --to-yaml.
# Keys, values and defaults: README.md, "YAML case files".
options:
  start: new                        # new, restart, new_with_checkpoints, restart_with_checkpoints
  kernel: quadratic                 # gaussian, quadratic, cubic_spline, wendland
  integrator: predictor_corrector   # predictor_corrector, verlet, symplectic, beeman
  density_filter: shepard           # none, shepard, mls
  filter_period: 30                 # steps between filter passes
  kernel_correction: none           # none, kernel, gradient
  viscosity: laminar_sps            # artificial, laminar, laminar_sps
  viscosity_value: 1.0e-06          # kinematic viscosity (m^2/s)
  vorticity: false                  # write the vorticity
  eos: tait                         # equation of state: tait, ideal_gas, morris
  h_swl: 3.0                        # depth for the speed of sound (m)
  sound_coef: 16.0                  # speed-of-sound coefficient (10 - 40)
  boundary: repulsive               # repulsive, dynamic
  wall_viscosity: 0.0002            # repulsive boundaries
  h_coefficient: 0.92               # h = coefficient * sqrt(dx^2 + dz^2)
  riemann: none                     # Riemann solver: none, conservative, non_conservative
  precision: double                 # of the solver's positions: single, double
domain:
  geometry: beach                   # box, beach, external
  lattice: simple_cubic             # fluid lattice: simple_cubic, body_centred_cubic
  length: 9.5                       # LX (m)
  height: 4.0                       # LZ (m)
  dx: 0.05                          # particle spacing (m)
  dz: 0.05
  flat_length: 2.25                 # flat bed before the beach (m)
  slope: 26.56505                   # beach slope (degrees)
  periodic: {x: false, y: false, z: false}
obstacles: []
wavemakers: []
gates: []
wedge:                              # sliding wedge
  top_above_swl: 0.3                # block top above the still-water level (m)
  specific_weight: 2.14             # read, not used
  length: 0.91                      # (m)
  height: 0.455
  width: 0.61
  dx: 0.04                          # particle spacing on the wedge (m)
  dz: 0.04
bodies: []                          # floating bodies
fluid:
  flat: {xmin: 0.05, xmax: 2.2, zmin: 0.05, zmax: 3.5} # water over the flat bed (m)
  slope: {xmin: 2.25, xmax: 9.5, zmin: 0.05, zmax: 3.5} # water over the beach (m)
time:
  end: 3.0                          # tmax (s)
  output_interval: 0.015            # out (s)
  output_start: 0.0                 # trec_ini (s)
  detailed_output: {interval: 0.0, start: 1.0, end: -1.0} # end < start: none
  dt: 0.00011                       # initial time step (s)
  variable_dt: true
  cfl: 0.1                          # Courant number
legacy:
  compiler: 1                       # the legacy makefile's compiler (ignored)
