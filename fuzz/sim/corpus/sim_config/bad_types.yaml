robot: {radius: [1, 2]}
answers: [{question: a, answer: b}, 3]
clock: {date: "2026-02-3x"}
