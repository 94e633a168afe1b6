; 'area' is declared twice, as in the IPC storage domain: once below object, once below
; surface. A store area is a surface only through the second declaration, so the task is
; solvable only when both parents are kept (Fast Downward merges them the same way).
(define (domain storage-types)
  (:requirements :strips :typing)
  (:types hoist surface place area - object
          container depot - place
          storearea transitarea - area
          area crate - surface)
  (:predicates (on ?c - crate ?s - surface) (clear ?s - surface) (in ?a - area ?p - place))
  (:action move-crate
    :parameters (?c - crate ?from ?to - surface)
    :precondition (and (on ?c ?from) (clear ?c) (clear ?to))
    :effect (and (on ?c ?to) (not (on ?c ?from)) (clear ?from) (not (clear ?to)))))
