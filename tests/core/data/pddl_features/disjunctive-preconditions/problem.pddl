; Optimal: take-key, disarm, pass: 3 steps (the card alone is not enough).
(define (problem door-1) (:domain door)
  (:init (alarm-on))
  (:goal (through)))
