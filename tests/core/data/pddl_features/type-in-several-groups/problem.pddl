; Optimal: c2 to s3, then c1 to s2: 2 steps.
(define (problem storage-types-1) (:domain storage-types)
  (:objects c1 c2 - crate s1 s2 s3 - storearea dep - depot)
  (:init (on c1 s1) (on c2 c1) (clear c2) (clear s2) (clear s3) (in s1 dep) (in s2 dep) (in s3 dep))
  (:goal (on c1 s2)))
