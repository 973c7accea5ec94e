grid: {origin: [0, 0], resolution: 1, rows: ["..", "."]}
robots: [{pose: [0.5, 0.5, 0]}]
tasks: []
