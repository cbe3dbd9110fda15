import { ProtocolError } from './protocol-error';

const utf8 = new TextEncoder();

/**
 * Appends protocol fields to a growing byte buffer: fixed-width integers, LEB128 varints
 * (unsigned, and signed through zigzag), float64 and length-prefixed UTF-8 strings.
 * Varints keep small numbers small, which is most of what a delta snapshot carries.
 */
export class ByteWriter {
  private buffer: Uint8Array;
  private view: DataView;
  private length = 0;

  constructor(initialCapacity = 64) {
    this.buffer = new Uint8Array(initialCapacity);
    this.view = new DataView(this.buffer.buffer);
  }

  /** Bytes written so far. */
  get size(): number {
    return this.length;
  }

  private reserve(bytes: number): void {
    if (this.length + bytes <= this.buffer.length) return;
    let capacity = this.buffer.length * 2;
    while (capacity < this.length + bytes) capacity *= 2;
    const grown = new Uint8Array(capacity);
    grown.set(this.buffer.subarray(0, this.length));
    this.buffer = grown;
    this.view = new DataView(grown.buffer);
  }

  u8(value: number): this {
    checkInteger(value, 0, 0xff, 'u8');
    this.reserve(1);
    this.buffer[this.length++] = value;
    return this;
  }

  u16(value: number): this {
    checkInteger(value, 0, 0xffff, 'u16');
    this.reserve(2);
    this.view.setUint16(this.length, value, true);
    this.length += 2;
    return this;
  }

  /** Two's-complement signed byte. */
  i8(value: number): this {
    checkInteger(value, -128, 127, 'i8');
    return this.u8(value & 0xff);
  }

  bool(value: boolean): this {
    return this.u8(value ? 1 : 0);
  }

  /** Unsigned LEB128, any safe integer ≥ 0 (at most 8 bytes). */
  varuint(value: number): this {
    checkInteger(value, 0, Number.MAX_SAFE_INTEGER, 'varuint');
    this.reserve(8);
    // Division instead of >>> so values above 2^32 survive.
    while (value >= 0x80) {
      this.buffer[this.length++] = (value % 0x80) | 0x80;
      value = Math.floor(value / 0x80);
    }
    this.buffer[this.length++] = value;
    return this;
  }

  /** Signed integer as zigzag (0, −1, 1, −2, … → 0, 1, 2, 3, …) then varuint. */
  varint(value: number): this {
    checkInteger(value, -(2 ** 52), 2 ** 52 - 1, 'varint');
    return this.varuint(value >= 0 ? value * 2 : -value * 2 - 1);
  }

  f64(value: number): this {
    if (!Number.isFinite(value)) throw new ProtocolError(`f64: ${value} is not finite`);
    this.reserve(8);
    this.view.setFloat64(this.length, value, true);
    this.length += 8;
    return this;
  }

  /** Length-prefixed raw bytes. */
  bytes(value: Uint8Array): this {
    this.varuint(value.length);
    this.reserve(value.length);
    this.buffer.set(value, this.length);
    this.length += value.length;
    return this;
  }

  /** Length-prefixed UTF-8; `maxBytes` is the limit the reader will enforce. */
  string(value: string, maxBytes: number): this {
    // A lone surrogate has no UTF-8 form (TextEncoder would write U+FFFD): refuse it rather than
    // send a string the reader gives back changed.
    if (loneSurrogate.test(value))
      throw new ProtocolError('string: not well-formed UTF-16 (a lone surrogate)');
    const encoded = utf8.encode(value);
    if (encoded.length > maxBytes) {
      throw new ProtocolError(`string: ${encoded.length} bytes is over the limit of ${maxBytes}`);
    }
    return this.bytes(encoded);
  }

  /** A copy of the bytes written. */
  finish(): Uint8Array {
    return this.buffer.slice(0, this.length);
  }
}

/** In a `u` regular expression a surrogate pair is one code point, so only lone halves match. */
const loneSurrogate = /\p{Cs}/u;

function checkInteger(value: number, min: number, max: number, kind: string): void {
  if (!Number.isInteger(value) || value < min || value > max) {
    throw new ProtocolError(`${kind}: ${value} is not an integer in [${min}, ${max}]`);
  }
}
