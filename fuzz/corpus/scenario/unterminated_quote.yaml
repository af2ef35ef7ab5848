name: "unterminated
duration: 1.0
