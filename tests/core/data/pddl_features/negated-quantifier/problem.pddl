; Swap two cars through the third spot: 3 steps.
(define (problem parking-1) (:domain parking)
  (:objects c1 c2 - car s1 s2 s3 - spot)
  (:init (at c1 s1) (at c2 s2))
  (:goal (and (at c1 s2) (at c2 s1))))
