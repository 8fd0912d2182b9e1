# SPHysics case for sphgen, converted from Case2.txt by sphgen --to-yaml.
# Keys, values and defaults: README.md, "YAML case files".
options:
  start: new                        # new, restart, new_with_checkpoints, restart_with_checkpoints
  kernel: cubic_spline              # gaussian, quadratic, cubic_spline, wendland
  integrator: predictor_corrector   # predictor_corrector, verlet, symplectic, beeman
  density_filter: none              # none, shepard, mls
  kernel_correction: none           # none, kernel, gradient
  viscosity: artificial             # artificial, laminar, laminar_sps
  viscosity_value: 0.08             # alpha
  vorticity: false                  # write the vorticity
  eos: tait                         # equation of state: tait, ideal_gas, morris
  h_swl: 0.15                       # depth for the speed of sound (m)
  sound_coef: 13.0                  # speed-of-sound coefficient (10 - 40)
  boundary: dynamic                 # repulsive, dynamic
  dbc_period: 1                     # steps between density corrections (1 = none)
  h_coefficient: 0.92               # h = coefficient * sqrt(dx^2 + dz^2)
  riemann: none                     # Riemann solver: none, conservative, non_conservative
  precision: single                 # of the solver's positions: single, double
domain:
  geometry: box                     # box, beach, external
  lattice: body_centred_cubic       # fluid lattice: simple_cubic, body_centred_cubic
  length: 2.0                       # LX (m)
  height: 0.16                      # LZ (m)
  dx: 0.005                         # particle spacing (m)
  dz: 0.005
  slope: 0.0                        # floor inclination (degrees)
  periodic: {x: false, y: false, z: false}
walls: []                           # internal walls: - {x: X, ztop: Z}
obstacles: []
wavemakers: []
gates:
  - x: 0.388                        # position (m)
    zmin: 0.0                       # bottom and top (m)
    zmax: 0.16
    velocity: [0.0, 1.5]            # [vx, vz] (m/s)
    t_start: 0.0                    # time the motion starts (s)
bodies: []                          # floating bodies
fluid:
  initial: fill                     # set, fill, drop
  correct_pressure: false           # hydrostatic pressure on the boundaries
  regions:                          # filled rectangles (m)
    - {xmin: 0.005, xmax: 0.376, zmin: 0.005, zmax: 0.15}
    - {xmin: 0.4, xmax: 1.995, zmin: 0.005, zmax: 0.018}
time:
  end: 1.2                          # tmax (s)
  output_interval: 0.01             # out (s)
  output_start: 0.0                 # trec_ini (s)
  detailed_output: {interval: 0.0005, start: 1.0, end: -1.0} # end < start: none
  dt: 0.0001                        # initial time step (s)
  variable_dt: true
  cfl: 0.2                          # Courant number
legacy:
  compiler: 1                       # the legacy makefile's compiler (ignored)
