robots: {count: 1, name: "x y"}
