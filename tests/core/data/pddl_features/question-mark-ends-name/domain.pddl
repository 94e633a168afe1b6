; No space before '?': Fast Downward reads "(at?p)" as "(at ?p)", and so must octamp.
(define (domain qmark)
  (:requirements :strips :typing)
  (:types place)
  (:predicates (at?p - place) (road?from ?to - place) (visited?p - place))
  (:action move
    :parameters (?from?to - place)
    :precondition (and (at?from) (road?from?to))
    :effect (and (not (at?from)) (at?to) (visited?to))))
