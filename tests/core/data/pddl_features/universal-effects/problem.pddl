; Optimal: put-in p1, put-in p2, move, take-out p1, take-out p2, move back: 6 steps.
(define (problem briefcase-1) (:domain briefcase)
  (:objects home office - location p1 p2 - portable)
  (:init (case-at home) (at p1 home) (at p2 home))
  (:goal (and (at p1 office) (at p2 office) (case-at home))))
