; Optimal: toggle l1, toggle l2: 2 steps.
(define (problem lamps-1) (:domain lamps)
  (:objects l1 l2 l3 - lamp)
  (:init (on l2) (on l3))
  (:goal (and (on l1) (not (on l2)) (on l3))))
