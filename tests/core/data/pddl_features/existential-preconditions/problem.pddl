; Optimal: move r1 r2, train r2: 2 steps (the box in r1 is light).
(define (problem gym-1) (:domain gym)
  (:objects r1 r2 - room light heavyone - box)
  (:init (robot-at r1) (in light r1) (in heavyone r2) (heavy heavyone) (door r1 r2) (door r2 r1))
  (:goal (strong)))
