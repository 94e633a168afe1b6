; An ADL goal (exists, forall, imply) over lamps that can be toggled or all switched off.
(define (domain lamps2)
  (:requirements :adl)
  (:types lamp)
  (:predicates (on ?l - lamp) (red ?l - lamp))
  (:action toggle
    :parameters (?l - lamp)
    :precondition ()
    :effect (and (when (on ?l) (not (on ?l))) (when (not (on ?l)) (on ?l))))
  (:action all-off
    :parameters ()
    :precondition (exists (?l - lamp) (on ?l))
    :effect (forall (?l - lamp) (not (on ?l)))))
