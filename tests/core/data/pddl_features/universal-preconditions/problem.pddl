; Optimal: put b2, finish: 2 steps (b1 is in already, b3 is blue).
(define (problem basket-1) (:domain basket)
  (:objects b1 b2 b3 - ball)
  (:init (red b1) (red b2) (in-basket b1))
  (:goal (finished)))
