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
 *   (Mark II only)            robot, once it hears WORKING: its count byte,
 *                             repeated (below)
 *   task done                 TAM: TAM_ROBOT_RIGHT or TAM_ROBOT_WRONG (Mark I)
 *                                  or, Mark II: TAM_ROBOT_DONE after each of
 *                                  the first m - 1 tasks of an attempt and
 *                                  RIGHT / WRONG on the whole sequence after
 *                                  the m-th
 *   robot leaves              TAM: silent (the dialogue starts over)
 *
 * The ID is the whole byte, so IDs need no flag bits (the original dialogue
 * sent 0x80|id and allowed 128 robots). The TAM takes the first byte it
 * receives after HELLO as the ID and ignores later bytes (Mark I).
 *
 * Mark II count byte. A Mark II runner restarts its attempt (CNT = 0)
 * whenever the guardians switch to the next candidate sequence, which the
 * TAMs cannot see; so the robot tells the booth CNT, the number of tasks it
 * has already done in its current attempt (0..m-1). Once it hears WORKING it
 * repeats tam_robot_count_byte(id, cnt) = (uint8_t)(id + 1 + cnt) instead of
 * its ID; on HELLO (again) it answers with its ID. The count byte is never
 * equal to the ID (for cnt <= 254), so repetitions of the ID still in flight
 * are told apart: a Mark II booth, while working, ignores bytes equal to the
 * ID and takes the first other byte b as the count,
 * tam_robot_count_from_byte(id, b) = (uint8_t)(b - id - 1), valid iff it is
 * below m (an invalid count is ignored and the booth keeps waiting). The
 * verdict is decided once the task duration has elapsed since the ID AND a
 * valid count has arrived. Mark I booths ignore every byte after the ID.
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

/* Robot -> TAM, Mark II: the count byte of robot `id` that has done `cnt`
 * tasks of its current attempt (0..m-1; any cnt <= 254 gives a byte != id). */
static inline uint8_t tam_robot_count_byte(uint8_t id, uint8_t cnt) {
  return (uint8_t)((unsigned)id + 1u + (unsigned)cnt);
}

/* The count carried by byte `b` from robot `id`: 0..254, or -1 when b == id
 * (a repetition of the ID, not a count byte). The caller checks it against m. */
static inline int tam_robot_count_from_byte(uint8_t id, uint8_t b) {
  if (b == id) return -1;
  return (int)(uint8_t)((unsigned)b - (unsigned)id - 1u);
}

#endif /* TSSWARM_PROTOCOL_TAM_ROBOT_H */
