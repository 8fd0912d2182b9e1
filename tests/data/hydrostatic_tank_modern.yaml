# The hydrostatic tank (tests/data/hydrostatic_tank.txt: 1.0 m x 0.4 m of
# still water) with the modern options of issue 15, at the legacy's
# speed-of-sound coefficient 10 and alpha = 0.1 (the legacy-numerics tank
# needs 40 and 0.3 to settle): mDBC on walls and floor five layers thick,
# Fourtakas density diffusion. Tests: hydrostatic_tank_modern (after 2 s:
# largest speed below 1 % of sqrt(g H), bottom pressure within 2 % of
# rho0 g H, the fluid no further than 0.6 spacings from the walls than it
# started). Keys: README.md, "YAML case files".
options:
  start: new                        # new, restart, new_with_checkpoints, restart_with_checkpoints
  kernel: wendland                  # gaussian, quadratic, cubic_spline, wendland
  integrator: predictor_corrector   # predictor_corrector, verlet, symplectic, beeman
  density_filter: mls               # none, shepard, mls
  filter_period: 30                 # steps between filter passes
  kernel_correction: none           # none, kernel, gradient
  viscosity: artificial             # artificial, laminar, laminar_sps
  viscosity_value: 0.1              # alpha
  vorticity: false                  # write the vorticity
  eos: tait                         # equation of state: tait, ideal_gas, morris
  h_swl: 0.4                        # depth for the speed of sound (m)
  sound_coef: 10.0                  # speed-of-sound coefficient (10 - 40)
  boundary: dynamic                 # repulsive, dynamic
  dbc_period: 1                     # steps between density corrections (1 = none)
  h_coefficient: 0.92               # h = coefficient * sqrt(dx^2 + dz^2)
  riemann: none                     # Riemann solver: none, conservative, non_conservative
  precision: single                 # of the solver's positions: single, double
physics:                            # beyond the legacy: written to PHYSICS beside INDAT
  density_diffusion: fourtakas      # density diffusion: none, molteni, fourtakas, antuono
  density_diffusion_delta: 0.1      # delta of the density diffusion
  mdbc: free_slip                   # modified dynamic boundaries: none, no_slip, free_slip
  shifting: none                    # particle shifting: none, lind
domain:
  geometry: box                     # box, beach, external
  lattice: body_centred_cubic       # fluid lattice: simple_cubic, body_centred_cubic
  length: 1.0                       # LX (m)
  height: 0.6                       # LZ (m)
  dx: 0.025                         # particle spacing (m)
  dz: 0.025
  slope: 0.0                        # floor inclination (degrees)
  periodic: {x: false, y: false, z: false}
  boundary_layers: 5                # as thick as the kernel's support (mDBC)
walls: []                           # internal walls: - {x: X, ztop: Z}
obstacles: []
wavemakers: []
gates: []
bodies: []                          # floating bodies
fluid:
  initial: fill                     # set, fill, drop
  correct_pressure: true            # hydrostatic pressure on the boundaries
  regions:                          # filled rectangles (m)
    - {xmin: 0.025, xmax: 0.975, zmin: -0.0125, zmax: 0.4}
time:
  end: 2.0                          # tmax (s)
  output_interval: 0.1              # out (s)
  output_start: 0.0                 # trec_ini (s)
  detailed_output: {interval: 0.0005, start: 1.0, end: -1.0} # end < start: none
  dt: 0.0001                        # initial time step (s)
  variable_dt: true
  cfl: 0.2                          # Courant number
legacy:
  compiler: 1                       # the legacy makefile's compiler (ignored)
