name: dup
duration: 1.0
duration: 2.0
