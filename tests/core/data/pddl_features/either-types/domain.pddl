; 'either' types for parameters, predicate arguments and constants; the problem declares an
; object of an either type, which belongs to each of its member types.
(define (domain either-pets)
  (:requirements :strips :typing)
  (:types cat dog fish)
  (:constants rex - (either dog))
  (:predicates (hungry ?a - (either cat dog fish)) (fed ?a - (either dog cat)) (bowl-full))
  (:action fill
    :parameters ()
    :precondition ()
    :effect (bowl-full))
  (:action feed
    :parameters (?a - (either cat dog))
    :precondition (and (hungry ?a) (bowl-full))
    :effect (and (fed ?a) (not (hungry ?a)) (not (bowl-full)))))
