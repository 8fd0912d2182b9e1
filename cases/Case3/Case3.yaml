# SPHysics case for sphgen, converted from Case3.txt by sphgen --to-yaml.
# Keys, values and defaults: README.md, "YAML case files".
options:
  start: new                        # new, restart, new_with_checkpoints, restart_with_checkpoints
  kernel: cubic_spline              # gaussian, quadratic, cubic_spline, wendland
  integrator: symplectic            # predictor_corrector, verlet, symplectic, beeman
  density_filter: shepard           # none, shepard, mls
  filter_period: 30                 # steps between filter passes
  kernel_correction: none           # none, kernel, gradient
  viscosity: laminar_sps            # artificial, laminar, laminar_sps
  viscosity_value: 1.0e-06          # kinematic viscosity (m^2/s)
  vorticity: false                  # write the vorticity
  eos: tait                         # equation of state: tait, ideal_gas, morris
  h_swl: 0.2                        # depth for the speed of sound (m)
  sound_coef: 16.0                  # speed-of-sound coefficient (10 - 40)
  boundary: repulsive               # repulsive, dynamic
  wall_viscosity: 1.0e-05           # repulsive boundaries
  h_coefficient: 0.92               # h = coefficient * sqrt(dx^2 + dz^2)
  riemann: none                     # Riemann solver: none, conservative, non_conservative
  precision: double                 # of the solver's positions: single, double
domain:
  geometry: beach                   # box, beach, external
  lattice: simple_cubic             # fluid lattice: simple_cubic, body_centred_cubic
  length: 3.75                      # LX (m)
  height: 0.3                       # LZ (m)
  dx: 0.01                          # particle spacing (m)
  dz: 0.01
  flat_length: 1.0                  # flat bed before the beach (m)
  slope: 4.2364                     # beach slope (degrees)
  periodic: {x: false, y: false, z: false}
obstacles: []
wavemakers:
  - type: piston_flap               # paddle: piston, piston_flap, piston_from_file
    x_centre: 0.13                  # mean x position (m)
    swl: 0.15                       # still-water level at the paddle (m)
    flap_length: 0.1344             # depth of the hinge below the bed (m)
    zmin: 0.0                       # bottom and top (m)
    zmax: 0.3
    t_start: 0.0                    # time the motion starts (s)
    components:                     # wave components: stroke (m), period (s), phase, start time (s)
      - {stroke: 0.2422, period: 1.4, phase: 0.0, t_start: 0.0}
gates: []
bodies: []                          # floating bodies
fluid:
  flat: {xmin: 0.0, xmax: 1.0, zmin: 0.025, zmax: 0.18} # water over the flat bed (m)
  slope: {xmin: 1.01, xmax: 3.75, zmin: 0.025, zmax: 0.18} # water over the beach (m)
time:
  end: 5.0                          # tmax (s)
  output_interval: 0.05             # out (s)
  output_start: 0.0                 # trec_ini (s)
  detailed_output: {interval: 0.0, start: 1.0, end: -1.0} # end < start: none
  dt: 4.5e-05                       # initial time step (s)
  variable_dt: true
  cfl: 0.2                          # Courant number
legacy:
  compiler: 1                       # the legacy makefile's compiler (ignored)
