// When an answer counts as the core's value: within 5e-4 of it relatively
// (a student working to four significant figures), or within 1e-6 absolutely
// where the value is zero or nearly so and a relative test would ask for
// impossible precision.
export const RELATIVE_TOLERANCE = 5e-4;
export const ABSOLUTE_TOLERANCE = 1e-6;

export const isClose = (answer, value) => Math.abs(answer - value)
  <= Math.max(RELATIVE_TOLERANCE * Math.abs(value), ABSOLUTE_TOLERANCE);
