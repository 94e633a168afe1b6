; Cost-optimal: honk (0), drive a b (3), drive b c (3): cost 6 in 3 steps; flying costs 10 in 2.
(define (problem costs-1) (:domain costs)
  (:objects a b c - place)
  (:init (at a) (road a b) (road b c) (air a c) (= (total-cost) 0))
  (:goal (and (at c) (honked)))
  (:metric minimize (total-cost)))
