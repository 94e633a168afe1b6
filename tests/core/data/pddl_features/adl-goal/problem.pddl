; Some lamp on and no red lamp on. Optimal: 2 steps (e.g. toggle l1, toggle l3; or all-off, toggle l3).
(define (problem lamps2-1) (:domain lamps2)
  (:objects l1 l2 l3 - lamp)
  (:init (red l1) (red l2) (on l1) (on l2))
  (:goal (and (exists (?l - lamp) (on ?l)) (forall (?l - lamp) (imply (red ?l) (not (on ?l)))))))
