; A constant the problem lists again among its objects (IPC problems do this); it stays one object.
(define (domain shared-constants)
  (:requirements :strips :typing)
  (:types place)
  (:constants home - place)
  (:predicates (at ?p - place) (road ?from ?to - place))
  (:action move
    :parameters (?from ?to - place)
    :precondition (and (at ?from) (road ?from ?to))
    :effect (and (not (at ?from)) (at ?to))))
