# An inverted pendulum on a cart, written as an `ode` (docs/scenario-format.md), balanced
# by a digital state-feedback controller at T = 0.01 s designed by pole placement on the
# ZOH model of its linearization upright. Cart of mass M on a track with viscous friction
# b, a point mass m on a massless rod of length l, theta from upright; F pushes the cart,
# `push` is a horizontal force on the bob (a tap). From the Lagrangian,
#   x'' = (F - b v + push sin(th)^2 + m sin(th) (l w^2 - g cos(th))) / (M + m sin(th)^2)
#   th'' = (g sin(th) - cos(th) x'' + push cos(th) / m) / l
# Upright (the operating point, all 0) the linearization's characteristic polynomial is
# s (s^3 + (b/M) s^2 - a s - a b/M + m g b/(M^2 l)), a = (M + m) g / (M l) = 21.58 1/s^2:
# poles 0, -0.091, -4.65 and +4.64 rad/s: unstable.
#
# Not a swing-up: the pendulum starts 0.3 rad (17 deg) from upright, a recovery the
# linear controller makes without a separate swing-up law (an energy-based swing-up from
# hanging down, with a switch to this balance law near upright, is left for the
# nonlinear blocks and events of issue 12). The cart is moved to x = 0.5 m at the same
# time, and at 4 s a 0.5 N tap on the bob for 0.1 s is rejected.
name: pendulum_swing_up_and_balance
description: cart-pole as an ode, state feedback at T = 0.01 s by pole placement, recovery from 0.3 rad, a tap at 4 s
duration: 10.0           # s
log_period: 0.005        # s
solver:
  rtol: 1.0e-8
  atol: 1.0e-10

plant:
  components:
    cart:
      type: ode
      states: {x: 0.0, v: 0.0, th: 0.3, w: 0.0}   # m, m/s, rad, rad/s
      inputs: [F, push]                            # N
      parameters: {M: 1.0, m: 0.1, l: 0.5, g: 9.81, b: 0.1}   # kg, kg, m, m/s^2, N s/m
      derivatives:
        x: v
        v: (F - b * v + push * sin(th)^2 + m * sin(th) * (l * w^2 - g * cos(th))) / (M + m * sin(th)^2)
        th: w
        w: (g * sin(th) - cos(th) * (F - b * v + push * sin(th)^2 + m * sin(th) * (l * w^2 - g * cos(th))) / (M + m * sin(th)^2) + push * cos(th) / m) / l
      outputs: {x: x, th: th}
  inputs:
    F: cart.F
    push: cart.push
  output: cart.x

controller:
  type: state_feedback
  period: 0.01           # s
  command: F
  states: [cart.x, cart.v, cart.th, cart.w]
  poles_s: [-2.0, -3.0, "-4+2j", "-4-2j"]   # rad/s, mapped by z = exp(s T)
  kr: auto               # zero steady-state error in x for a step

setpoint: {type: step, value: 0.5}   # m

disturbances:
  inputs:
    push:
      type: sum
      terms:
        - {type: step, value: 0.5, time: 4.0}    # N
        - {type: step, value: -0.5, time: 4.1}

specs:
  # The recovery and the move to 0.5 m, before the tap (this run: 1.86 s, 13.0 %, 10.6 N).
  - {metric: settling_time_5, to: 4.0, max: 2.0}    # s
  - {metric: overshoot_pct, to: 4.0, max: 15.0}     # %
  - {metric: max_abs_u, max: 12.0}                  # N
  # The tap: the cart runs 0.32 m off to catch the pendulum, and is back by the end.
  - {metric: disturbance_peak, after: 4.0, max: 0.35}   # m
  - {metric: steady_state_error, max: 1.0e-3}       # m
  - {metric: steady_state_error, min: -1.0e-3}
