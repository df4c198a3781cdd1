/* tam_robot.h: the byte dialogue between a robot inside a TAM and the TAM's
 * controller (the experiment logic behind the TAM). Plain C99, shared by the
 * robot controller, the experiment layer and the TAM firmware, which only
 * relays the bytes (WRITE_ROBOT / CURRENT_STATE of the coordinator protocol).
 * docs/protocols/tam-robot.md.
 *
 * The carrier is the ircom infrared link: one byte per word; while a robot is
 * inside, the TAM repeats its current byte every 200 ms; the robot repeats its
 * current byte every control step. Both ends therefore treat the link as a
 * pair of "current values", and a repeated byte means nothing new.
 *
 *   robot enters              TAM: TAM_ROBOT_HELLO
 *   robot hears HELLO         robot: its one-byte ID (0..255), repeated
 *   TAM has the ID            TAM: TAM_ROBOT_WORKING for the task's duration
 *   task done                 TAM: TAM_ROBOT_RIGHT or TAM_ROBOT_WRONG (Mark I)
 *                                  or TAM_ROBOT_DONE (no feedback, Mark II)
 *   robot leaves              TAM: silent (the dialogue starts over)
 *
 * The ID is the whole byte, so IDs need no flag bits (the original dialogue
 * sent 0x80|id and allowed 128 robots). The TAM takes the first byte it
 * receives after HELLO as the ID and ignores later bytes.
 */
#ifndef TSSWARM_PROTOCOL_TAM_ROBOT_H
#define TSSWARM_PROTOCOL_TAM_ROBOT_H

#include <stdint.h>

/* TAM -> robot */
#define TAM_ROBOT_HELLO   ((uint8_t)0x10) /* robot detected: send your ID */
#define TAM_ROBOT_WORKING ((uint8_t)0x11) /* ID received, task in progress */
#define TAM_ROBOT_DONE    ((uint8_t)0x7E) /* task done, no feedback (Mark II) */
#define TAM_ROBOT_RIGHT   ((uint8_t)0x7F) /* task done, in the right order */
#define TAM_ROBOT_WRONG   ((uint8_t)0x70) /* task done, in the wrong order */

/* 1 if `b` is a byte a TAM may send, 0 otherwise. */
static inline int tam_robot_is_tam_byte(uint8_t b) {
  return b == TAM_ROBOT_HELLO || b == TAM_ROBOT_WORKING || b == TAM_ROBOT_DONE || b == TAM_ROBOT_RIGHT ||
         b == TAM_ROBOT_WRONG;
}

#endif /* TSSWARM_PROTOCOL_TAM_ROBOT_H */
