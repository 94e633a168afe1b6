; 'forall' with 'when' in an effect (the briefcase domain): moving the case moves what is in it.
(define (domain briefcase)
  (:requirements :strips :typing :equality :conditional-effects :negative-preconditions)
  (:types location portable)
  (:predicates (case-at ?l - location) (at ?o - portable ?l - location) (in ?o - portable))
  (:action move
    :parameters (?from ?to - location)
    :precondition (and (case-at ?from) (not (= ?from ?to)))
    :effect (and (case-at ?to) (not (case-at ?from))
                 (forall (?o - portable) (when (in ?o) (and (at ?o ?to) (not (at ?o ?from)))))))
  (:action put-in
    :parameters (?o - portable ?l - location)
    :precondition (and (at ?o ?l) (case-at ?l) (not (in ?o)))
    :effect (in ?o))
  (:action take-out
    :parameters (?o - portable)
    :precondition (in ?o)
    :effect (not (in ?o))))
