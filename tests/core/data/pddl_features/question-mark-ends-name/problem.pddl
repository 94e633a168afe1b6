; Optimal: a -> c -> d -> c -> b, 4 steps.
(define (problem qmark-1) (:domain qmark)
  (:objects a b c d - place)
  (:init (at a) (road a b) (road b a) (road b c) (road c b) (road c d) (road d c) (road a c))
  (:goal (and (visited d) (at b))))
