; Unit cost: honk, fly a c: 2 steps.
(define (problem costs-2) (:domain costs)
  (:objects a b c - place)
  (:init (at a) (road a b) (road b c) (air a c))
  (:goal (and (at c) (honked))))
