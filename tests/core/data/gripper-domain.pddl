; The gripper domain (a robot with two grippers moving balls between rooms), untyped with
; static type predicates, written for octamp's tests.
(define (domain gripper)
  (:requirements :strips :equality)
  (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g) (carry ?o ?g))
  (:action move
    :parameters (?from ?to)
    :precondition (and (room ?from) (room ?to) (not (= ?from ?to)) (at-robby ?from))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick
    :parameters (?obj ?room ?g)
    :precondition (and (ball ?obj) (room ?room) (gripper ?g) (at ?obj ?room) (at-robby ?room) (free ?g))
    :effect (and (carry ?obj ?g) (not (at ?obj ?room)) (not (free ?g))))
  (:action drop
    :parameters (?obj ?room ?g)
    :precondition (and (ball ?obj) (room ?room) (gripper ?g) (carry ?obj ?g) (at-robby ?room))
    :effect (and (at ?obj ?room) (free ?g) (not (carry ?obj ?g)))))
