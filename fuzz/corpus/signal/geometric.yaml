{type: geometric, ratio: 0.5, amplitude: 2, period: 0.1}
