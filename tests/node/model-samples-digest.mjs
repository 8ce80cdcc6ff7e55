// The digest tests/fixtures/model_samples.json gives each case: FNV-1a, 64
// bits, over the little-endian bytes of the Float64Arrays in turn, as hex.
// Shared by the Node test and the browser test (which runs it in the page).
export function sampleDigest(arrays) {
  let hash = 0xcbf29ce484222325n;
  for (const values of arrays) {
    const bytes = new Uint8Array(values.buffer, values.byteOffset, values.byteLength);
    for (const byte of bytes) hash = ((hash ^ BigInt(byte)) * 0x100000001b3n) & 0xffffffffffffffffn;
  }
  return hash.toString(16).padStart(16, '0');
}
