name: alias_cycle
duration: 1.0
setpoint: &s {type: sum, terms: [*s]}
