; c on b on a; goal: a above c, b not buried. Optimal: unstack c b, putdown c, unstack b a,
; putdown b, pickup a, stack a c: 6 steps.
(define (problem derived-towers-1) (:domain derived-towers)
  (:objects a b c - block)
  (:init (ontable a) (on b a) (on c b) (handempty))
  (:goal (and (above a c) (not (buried b)))))
