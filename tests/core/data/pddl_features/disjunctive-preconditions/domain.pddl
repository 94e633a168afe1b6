; 'or' and 'imply' in a precondition: the door opens with a key or a card, but while the alarm
; is on only after it was disarmed, which needs the key.
(define (domain door)
  (:requirements :strips :disjunctive-preconditions)
  (:predicates (has-key) (has-card) (alarm-on) (disarmed) (through))
  (:action take-key :parameters () :precondition () :effect (has-key))
  (:action take-card :parameters () :precondition () :effect (has-card))
  (:action disarm :parameters () :precondition (has-key) :effect (disarmed))
  (:action pass
    :parameters ()
    :precondition (and (or (has-key) (has-card)) (imply (alarm-on) (disarmed)))
    :effect (through)))
