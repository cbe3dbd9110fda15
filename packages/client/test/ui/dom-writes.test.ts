import { describe, expect, it } from 'vitest';
import { HiddenWriter, TextWriter, TranslateWriter } from '../../src/ui/dom-writes';

/** A stand-in for a DOM node that counts the writes of each property. */
function countingNode() {
  const writes = { text: 0, hidden: 0, transform: 0 };
  let text = '';
  let hidden = false;
  let transform = '';
  return {
    writes,
    node: {
      get data() {
        return text;
      },
      set data(value: string) {
        writes.text++;
        text = value;
      },
      get hidden() {
        return hidden;
      },
      set hidden(value: boolean) {
        writes.hidden++;
        hidden = value;
      },
    },
    style: {
      get transform() {
        return transform;
      },
      set transform(value: string) {
        writes.transform++;
        transform = value;
      },
    },
  };
}

describe('DOM writes only on change (ui/dom-writes.ts)', () => {
  it('writes a text once over 600 frames that show the same lap, then once per change', () => {
    const { node, writes } = countingNode();
    const lap = new TextWriter(node);
    for (let frame = 0; frame < 600; frame++) lap.write(`Lap ${frame < 300 ? 1 : 2}/3`);
    expect(writes.text).toBe(2);
    expect(node.data).toBe('Lap 2/3');
  });

  it('writes a clock in tenths ten times a second, not every frame', () => {
    const { node, writes } = countingNode();
    const clock = new TextWriter(node);
    // 60 frames a second for 10 s, the text in tenths of a second.
    for (let frame = 0; frame < 600; frame++) clock.write(`${Math.floor(frame / 6) / 10} s`);
    expect(writes.text).toBe(100);
  });

  it('writes hidden only when it flips', () => {
    const { node, writes } = countingNode();
    const wrongWay = new HiddenWriter(node);
    for (let frame = 0; frame < 100; frame++) wrongWay.write(frame >= 50 && frame < 60);
    expect(writes.hidden).toBe(2);
    expect(node.hidden).toBe(false);
  });

  it('moves a name tag by transform only when it moves by a quarter pixel or more', () => {
    const { style, writes } = countingNode();
    const tag = new TranslateWriter(style, ' translate(-50%, -100%)');
    for (let frame = 0; frame < 100; frame++) tag.write(120.01, 40 + (frame < 50 ? 0 : 0.3));
    expect(writes.transform).toBe(2);
    expect(style.transform).toBe('translate(120px, 40.25px) translate(-50%, -100%)');
    // A car moving a pixel a frame moves its tag every frame.
    for (let frame = 0; frame < 100; frame++) tag.write(frame, 40);
    expect(writes.transform).toBe(102);
  });
});
