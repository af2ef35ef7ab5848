{type: alternating, amplitude: 1}
