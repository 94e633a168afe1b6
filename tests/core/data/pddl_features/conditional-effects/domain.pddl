; 'when': a toggle's two conditional effects are both decided in the state before it, so
; it switches a lamp over (applied one after the other they would undo each other).
(define (domain lamps)
  (:requirements :strips :typing :conditional-effects :negative-preconditions)
  (:types lamp)
  (:predicates (on ?l - lamp))
  (:action toggle
    :parameters (?l - lamp)
    :precondition ()
    :effect (and (when (on ?l) (not (on ?l))) (when (not (on ?l)) (on ?l)))))
