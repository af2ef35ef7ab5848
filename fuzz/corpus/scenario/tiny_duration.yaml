name: tiny
duration: 1.0e-12
log_period: 1.0e-9
