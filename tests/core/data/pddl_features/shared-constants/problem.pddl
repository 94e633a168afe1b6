; Optimal: shop -> park -> home, 2 steps.
(define (problem shared-constants-1) (:domain shared-constants)
  (:objects shop park - place home - place)
  (:init (at shop) (road shop park) (road park home) (road home shop))
  (:goal (at home)))
