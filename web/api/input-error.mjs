/**
 * Invalid input. The message names the broken rule, as the core words it;
 * keys (a frozen array) holds the keys of the values it concerns, as the
 * caller wrote them in that argument: ['rJ'], ['jHat', 'rJ'], ['from'] for a
 * sweep's range, ['v'] for a trajectory's samples v. A front end places the
 * message by them, never by its words; keys is empty for a rule that concerns
 * no one value (an argument that is not an object).
 */
export class AccelInputError extends Error {
  constructor(message, keys = []) {
    super(message);
    this.name = 'AccelInputError';
    this.keys = Object.freeze([...keys]);
  }
}
