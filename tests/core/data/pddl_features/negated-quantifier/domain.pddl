; A negated 'exists' in a precondition: a car may only drive to a free spot.
(define (domain parking)
  (:requirements :strips :typing :existential-preconditions :negative-preconditions)
  (:types car spot)
  (:predicates (at ?c - car ?s - spot))
  (:action move
    :parameters (?c - car ?from ?to - spot)
    :precondition (and (at ?c ?from) (not (exists (?d - car) (at ?d ?to))))
    :effect (and (at ?c ?to) (not (at ?c ?from)))))
