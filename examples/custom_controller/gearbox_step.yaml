# The gearbox alone between a torque source and the seed's rotor, open loop: a step of
# T0 = 100 N m into torque_in (the set-point drives the first plant input). main.cpp
# checks the trace against the closed form, with tau = J / b:
#   load side   w_out(t) = (eta n T0 / b) (1 - exp(-t / tau))
#               theta(t) = (eta n T0 / b) (t - tau (1 - exp(-t / tau)))
#   motor side  w_in(t)  = n w_out(t) = (T0 / b_eq) (1 - exp(-t / tau)),
#               the response of the reflected load J_eq = J / (eta n^2), b_eq = b / (eta n^2)
name: gearbox_step
description: a torque step through a gearbox (n = 3, eta = 0.9) into the seed rotor
duration: 0.5            # s, six time constants J / b = 1/12 s
log_period: 0.005        # s
solver: {method: bdf, rtol: 1.0e-10, atol: 1.0e-12}

plant:
  components:
    gearbox: {type: gearbox, n: 3.0, eta: 0.9}
    rotor: {type: rotor, J: 20.0, b: 240.0}
  connections:
    - gearbox.torque_out -> rotor.torque
    - rotor.w -> gearbox.w_out
  inputs:
    torque: gearbox.torque_in
    tau_load: rotor.tau_load
  output: gearbox.w_in

setpoint: {type: step, value: 100.0}   # N m, applied to torque
