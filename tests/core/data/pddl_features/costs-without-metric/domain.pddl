; The domain increases total-cost, but the problem has no :metric: every action costs 1, as in
; Fast Downward.
(define (domain costs)
  (:requirements :strips :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place) (air ?a ?b - place) (honked))
  (:functions (total-cost) - number)
  (:action drive
    :parameters (?a ?b - place)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) 3)))
  (:action fly
    :parameters (?a ?b - place)
    :precondition (and (at ?a) (air ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) 10)))
  (:action honk
    :parameters ()
    :precondition ()
    :effect (honked)))
