/**
 * Invalid input. The message names the broken rule, as the core words it, in
 * ASCII like the CLI ('J_min = Jhat - rJ = 1 - 1.2 = -0.2 must be > 0');
 * lessonMessage is the same message in the lesson's notation, as the lab shows
 * it ('J_min = Ĵ − r_J = 1 − 1.2 = −0.2 must be > 0'). keys (a frozen array)
 * holds the keys of the values it concerns, as the caller wrote them in that
 * argument: ['rJ'], ['jHat', 'rJ'], ['from'] for a sweep's range, ['v'] for a
 * trajectory's samples v. A front end places the message by them, never by
 * its words; keys is empty for a rule that concerns no one value (an argument
 * that is not an object).
 */
export class AccelInputError extends Error {
  constructor(message, keys = [], lessonMessage = message) {
    super(message);
    this.name = 'AccelInputError';
    this.keys = Object.freeze([...keys]);
    this.lessonMessage = lessonMessage;
  }
}
