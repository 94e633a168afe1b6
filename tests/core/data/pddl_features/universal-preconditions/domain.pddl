; 'forall' (with 'imply') in a precondition: the game ends once every red ball is in the basket.
(define (domain basket)
  (:requirements :strips :typing :universal-preconditions :disjunctive-preconditions :negative-preconditions)
  (:types ball)
  (:predicates (in-basket ?b - ball) (red ?b - ball) (finished))
  (:action put
    :parameters (?b - ball)
    :precondition (not (in-basket ?b))
    :effect (in-basket ?b))
  (:action finish
    :parameters ()
    :precondition (forall (?b - ball) (imply (red ?b) (in-basket ?b)))
    :effect (finished)))
