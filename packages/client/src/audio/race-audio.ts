import { type CarState, countdownCall, type RaceStatus } from '@nvmc/core';
import { countdownBeepHz, engineTone, impactLevel, squealLevel } from './engine-tone';
import { whiteNoise } from './white-noise';

/** What the race sounds like this frame: every car, which is the player's, the race's clock. */
export interface RaceAudioView {
  cars: readonly CarState[];
  playerCarId: number;
  status: Pick<RaceStatus, 'tick' | 'raceStartTick'>;
}

/** The audio graph's values, read back from its AudioParams (`state().ui.sound`). */
export interface RaceAudioFigures {
  /** The player's engine's fundamental and loudness now. */
  engineHz: number;
  engineGain: number;
  /** The tyre squeal's loudness now. */
  squealGain: number;
  /** Rivals' engines placed in 3D (one PannerNode each). */
  rivals: number;
  /** Countdown beeps and impacts played so far. */
  beeps: number;
  impacts: number;
}

/** How fast a parameter follows its target, seconds (setTargetAtTime): smooth, without lagging the car. */
const followSeconds = 0.04;
/** Ticks between two frames beyond which the clock jumped (a seek): no impact is read from it. */
const seekTicks = 10;
/** Shortest gap between two impact sounds, ticks (a scrape along a wall is one sound, not sixty). */
const impactGapTicks = 12;

/** One engine: a sawtooth and a square an octave down, through a low-pass filter, into its gain. */
class EngineVoice {
  readonly gain: GainNode;
  private readonly main: OscillatorNode;
  private readonly sub: OscillatorNode;
  private readonly filter: BiquadFilterNode;

  constructor(
    context: BaseAudioContext,
    output: AudioNode,
    private readonly level: number,
  ) {
    this.main = new OscillatorNode(context, { type: 'sawtooth', frequency: 45 });
    this.sub = new OscillatorNode(context, { type: 'square', frequency: 22.5 });
    this.filter = new BiquadFilterNode(context, { type: 'lowpass', frequency: 800, Q: 2 });
    this.gain = new GainNode(context, { gain: 0 });
    const subGain = new GainNode(context, { gain: 0.5 });
    this.main.connect(this.filter);
    this.sub.connect(subGain).connect(this.filter);
    this.filter.connect(this.gain).connect(output);
    this.main.start();
    this.sub.start();
  }

  get frequency(): AudioParam {
    return this.main.frequency;
  }

  set(car: CarState, at: number): void {
    const tone = engineTone(car.speed, car.input.throttle, car.spec.engineCutoffSpeed);
    this.main.frequency.setTargetAtTime(tone.frequencyHz, at, followSeconds);
    this.sub.frequency.setTargetAtTime(tone.frequencyHz / 2, at, followSeconds);
    this.filter.frequency.setTargetAtTime(tone.cutoffHz, at, followSeconds);
    this.gain.gain.setTargetAtTime(tone.gain * this.level, at, followSeconds);
  }

  stop(): void {
    this.main.stop();
    this.sub.stop();
    this.gain.disconnect();
  }
}

/**
 * The race's sound (issue 18, item 6) on a Web Audio graph: the player's engine, its tyres' squeal and
 * impacts at the listener, every rival's engine through a PannerNode at its car (the listener rides in
 * the player's car, facing its heading), and the countdown's beeps; all into one master gain (volume).
 * `update` is called once an animation frame with the race as it stands.
 */
export class RaceAudio {
  private readonly master: GainNode;
  private readonly engine: EngineVoice;
  private readonly squeal: GainNode;
  private readonly noise: AudioBuffer;
  private readonly rivals = new Map<number, { voice: EngineVoice; panner: PannerNode }>();
  private lastCall: string | null = null;
  private last: { tick: number; velocity: readonly number[] } | null = null;
  private lastImpactTick = Number.NEGATIVE_INFINITY;
  private beeps = 0;
  private impacts = 0;

  constructor(
    private readonly context: BaseAudioContext,
    volume: number,
  ) {
    this.master = new GainNode(context, { gain: volume });
    this.master.connect(context.destination);
    this.engine = new EngineVoice(context, this.master, 0.5);
    this.noise = whiteNoise(context, 1);
    const hiss = new AudioBufferSourceNode(context, { buffer: this.noise, loop: true });
    const band = new BiquadFilterNode(context, { type: 'bandpass', frequency: 2400, Q: 6 });
    this.squeal = new GainNode(context, { gain: 0 });
    hiss.connect(band).connect(this.squeal).connect(this.master);
    hiss.start();
  }

  /** The master volume in [0, 1]. */
  setVolume(volume: number): void {
    this.master.gain.setTargetAtTime(volume, this.context.currentTime, followSeconds);
  }

  update(view: RaceAudioView): void {
    const at = this.context.currentTime;
    const player = view.cars.find((car) => car.id === view.playerCarId);
    if (!player) return;
    this.engine.set(player, at);
    this.squeal.gain.setTargetAtTime(
      0.35 * squealLevel(player.speed, player.forwardSpeed),
      at,
      followSeconds,
    );
    this.listenFrom(player);
    this.placeRivals(view.cars, player.id, at);
    this.beepOnCall(countdownCall(view.status), at);
    this.impactOnJolt(player, view.status.tick, at);
  }

  figures(): RaceAudioFigures {
    return {
      engineHz: this.engine.frequency.value,
      engineGain: this.engine.gain.gain.value,
      squealGain: this.squeal.gain.value,
      rivals: this.rivals.size,
      beeps: this.beeps,
      impacts: this.impacts,
    };
  }

  /** Stops every voice (a new race makes a new graph's rivals; the page leaving stops all). */
  dispose(): void {
    this.engine.stop();
    for (const rival of this.rivals.values()) rival.voice.stop();
    this.rivals.clear();
    this.master.disconnect();
  }

  /** The listener sits in the player's car, facing along its heading [sin θ, 0, cos θ], y up. */
  private listenFrom(car: CarState): void {
    const listener = this.context.listener;
    const [x, y, z] = car.position;
    listener.positionX.value = x;
    listener.positionY.value = y + 1;
    listener.positionZ.value = z;
    listener.forwardX.value = Math.sin(car.orientation);
    listener.forwardY.value = 0;
    listener.forwardZ.value = Math.cos(car.orientation);
    listener.upX.value = 0;
    listener.upY.value = 1;
    listener.upZ.value = 0;
  }

  /** Every other car's engine, panned and attenuated by its distance from the listener. */
  private placeRivals(cars: readonly CarState[], playerId: number, at: number): void {
    const present = new Set<number>();
    for (const car of cars) {
      if (car.id === playerId) continue;
      present.add(car.id);
      let rival = this.rivals.get(car.id);
      if (!rival) {
        // Inverse distance: full at 6 m, a quarter at 24 m; equal-power panning (HRTF costs far more CPU).
        const panner = new PannerNode(this.context, {
          panningModel: 'equalpower',
          distanceModel: 'inverse',
          refDistance: 6,
          rolloffFactor: 1,
        });
        panner.connect(this.master);
        rival = { voice: new EngineVoice(this.context, panner, 0.35), panner };
        this.rivals.set(car.id, rival);
      }
      rival.panner.positionX.value = car.position[0];
      rival.panner.positionY.value = car.position[1];
      rival.panner.positionZ.value = car.position[2];
      rival.voice.set(car, at);
    }
    // Cars that left (a room's player went away): their engines stop.
    for (const [id, rival] of this.rivals)
      if (!present.has(id)) {
        rival.voice.stop();
        rival.panner.disconnect();
        this.rivals.delete(id);
      }
  }

  /** A beep when the countdown's call changes: "3", "2", "1" at 440 Hz, "GO" at 880 Hz and longer. */
  private beepOnCall(call: string | null, at: number): void {
    if (call === this.lastCall) return;
    this.lastCall = call;
    const hz = countdownBeepHz(call);
    if (hz === null) return;
    const length = call === 'GO' ? 0.45 : 0.15;
    const tone = new OscillatorNode(this.context, { type: 'square', frequency: hz });
    const envelope = new GainNode(this.context, { gain: 0 });
    envelope.gain.setValueAtTime(0.25, at);
    envelope.gain.setTargetAtTime(0, at + length * 0.6, length * 0.15);
    tone.connect(envelope).connect(this.master);
    tone.start(at);
    tone.stop(at + length * 1.5);
    this.beeps++;
  }

  /** A thud when the player's car is jolted harder than its engine or brakes can (a contact). */
  private impactOnJolt(car: CarState, tick: number, at: number): void {
    const last = this.last;
    this.last = { tick, velocity: [...car.linearVelocity] };
    if (!last || tick <= last.tick || tick - last.tick > seekTicks) return;
    const dt = (tick - last.tick) / 60;
    const dv = Math.hypot(
      car.linearVelocity[0] - last.velocity[0],
      car.linearVelocity[1] - last.velocity[1],
      car.linearVelocity[2] - last.velocity[2],
    );
    const jolt = Math.max(Math.hypot(...car.linearAcceleration), dv / dt);
    const level = impactLevel(jolt);
    if (level === 0 || tick - this.lastImpactTick < impactGapTicks) return;
    this.lastImpactTick = tick;
    const thud = new AudioBufferSourceNode(this.context, { buffer: this.noise });
    const low = new BiquadFilterNode(this.context, { type: 'lowpass', frequency: 700 });
    const envelope = new GainNode(this.context, { gain: 0.8 * level });
    envelope.gain.setTargetAtTime(0, at + 0.02, 0.06);
    thud.connect(low).connect(envelope).connect(this.master);
    thud.start(at);
    thud.stop(at + 0.4);
    this.impacts++;
  }
}
