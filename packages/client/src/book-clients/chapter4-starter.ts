/**
 * A starter for chapter 4 in the book's shape, to copy and grow (docs/chapters.md, "Writing a
 * client"): the race's curbs on the ground and every car as a box on four wheels, built on a matrix
 * stack from the car's frame (book 4.4.2 Hierarchies of Frames), seen from above and behind the
 * player's car with gl-matrix's lookAt and perspective (book 4.6.1 Placing the View Reference Frame,
 * 4.6.2.1 Perspective Projection; the chase camera of 4.10.1). W/A/S/D or the arrows drive, once the
 * 3 s countdown is over (`&countdown=0` skips it).
 *
 * What it imports is what a learner's client may import: gl-matrix, the `MatrixStack` of
 * `render/math/matrix-stack.ts` and the meshes of `@nvmc/scene` (a `Mesh` is positions x, y, z per
 * vertex and three indices per triangle, counter-clockwise seen from outside). Plain WebGL2 calls
 * otherwise. The `TODO` comments are chapter 4's exercises.
 */
import { cube, cylinder, type Mesh } from '@nvmc/scene';
import { mat4, vec3 } from 'gl-matrix';
import type { NvmcClient, NvmcGame, NvmcPlayer } from '../nvmc-client';
import { MatrixStack } from '../render/math/matrix-stack';

const vertexShaderSource = `#version 300 es
in vec3 aPosition;
uniform mat4 uModelViewProjection;
void main() {
  gl_Position = uModelViewProjection * vec4(aPosition, 1.0);
}`;

const fragmentShaderSource = `#version 300 es
precision mediump float;
uniform vec4 uColor;
out vec4 fragColor;
void main() {
  fragColor = uColor;
}`;

/** Which control each key holds (the book's `carMotionKey`). */
const carMotionKey: Record<string, (game: NvmcGame, on: boolean) => void> = {
  W: (game, on) => {
    game.playerAccelerate = on;
  },
  ArrowUp: (game, on) => {
    game.playerAccelerate = on;
  },
  S: (game, on) => {
    game.playerBrake = on;
  },
  ArrowDown: (game, on) => {
    game.playerBrake = on;
  },
  A: (game, on) => {
    game.playerSteerLeft = on;
  },
  ArrowLeft: (game, on) => {
    game.playerSteerLeft = on;
  },
  D: (game, on) => {
    game.playerSteerRight = on;
  },
  ArrowRight: (game, on) => {
    game.playerSteerRight = on;
  },
};

function compile(gl: WebGL2RenderingContext, type: number, source: string, stage: string): WebGLShader {
  const shader = gl.createShader(type);
  if (!shader) throw new Error(`book client chapter4-starter: gl.createShader(${stage}) failed`);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS))
    throw new Error(
      `book client chapter4-starter: the ${stage} shader does not compile:\n${gl.getShaderInfoLog(shader)}`,
    );
  return shader;
}

/** A mesh in GPU memory: its vertex array (positions at location 0) and its indices. */
interface GpuMesh {
  vertexArray: WebGLVertexArrayObject;
  count: number;
  indexType: number;
}

function upload(gl: WebGL2RenderingContext, mesh: Mesh): GpuMesh {
  const vertexArray = gl.createVertexArray();
  gl.bindVertexArray(vertexArray);
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, mesh.positions, gl.STATIC_DRAW);
  gl.enableVertexAttribArray(0);
  gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, mesh.indices, gl.STATIC_DRAW);
  gl.bindVertexArray(null);
  const indexType = mesh.indices instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
  return { vertexArray, count: mesh.indices.length, indexType };
}

/** A line loop through a curb's points, a few centimetres above the ground. */
function curbLine(points: readonly (readonly number[])[]): Float32Array {
  const line = new Float32Array(points.length * 3);
  for (const [i, point] of points.entries()) line.set([point[0], 0.05, point[2]], 3 * i);
  return line;
}

interface StarterClient extends NvmcClient {
  program?: WebGLProgram;
  uniforms?: { modelViewProjection: WebGLUniformLocation; color: WebGLUniformLocation };
  box?: GpuMesh;
  wheel?: GpuMesh;
  curbs?: { vertexArray: WebGLVertexArrayObject; count: number }[];
  stack?: MatrixStack;
  viewProjection?: mat4;
  drawMesh?(mesh: GpuMesh, color: readonly number[]): void;
  drawCar?(car: NvmcPlayer, color: readonly number[]): void;
}

export function createChapter4Starter(): NvmcClient {
  const client: StarterClient = {
    onInitialize() {
      const gl = this.ui!.gl;
      const program = gl.createProgram();
      gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, vertexShaderSource, 'vertex'));
      gl.attachShader(program, compile(gl, gl.FRAGMENT_SHADER, fragmentShaderSource, 'fragment'));
      gl.bindAttribLocation(program, 0, 'aPosition');
      gl.linkProgram(program);
      if (!gl.getProgramParameter(program, gl.LINK_STATUS))
        throw new Error(
          `book client chapter4-starter: the program does not link:\n${gl.getProgramInfoLog(program)}`,
        );
      this.program = program;
      this.uniforms = {
        modelViewProjection: gl.getUniformLocation(program, 'uModelViewProjection')!,
        color: gl.getUniformLocation(program, 'uColor')!,
      };
      // The book's primitives (chapter 3): the cube is [-1, 1]³, the cylinder stands on y = 0, radius 1, 2 high.
      this.box = upload(gl, cube());
      this.wheel = upload(gl, cylinder({ resolution: 12 }));
      const track = this.game!.race.track;
      this.curbs = [track.leftCurb, track.rightCurb].map((curb) => {
        const vertexArray = gl.createVertexArray();
        gl.bindVertexArray(vertexArray);
        gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
        gl.bufferData(gl.ARRAY_BUFFER, curbLine(curb), gl.STATIC_DRAW);
        gl.enableVertexAttribArray(0);
        gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
        gl.bindVertexArray(null);
        return { vertexArray, count: curb.length };
      });
      this.stack = new MatrixStack();
      this.viewProjection = mat4.create();
      this.log!(`chapter 4 starter on "${this.game!.race.name}": drive with W/A/S/D or the arrows`);
    },

    onKeyDown(keyCode) {
      carMotionKey[keyCode]?.(this.game!, true);
      // TODO (exercise): a key that switches to a view from straight above (mat4.ortho), as client 4.0.
    },

    onKeyUp(keyCode) {
      carMotionKey[keyCode]?.(this.game!, false);
    },

    onAnimate() {
      this.ui!.postDrawEvent();
    },

    onDraw() {
      const gl = this.ui!.gl;
      const { width, height } = this.ui!;
      gl.viewport(0, 0, width, height);
      gl.clearColor(0.35, 0.55, 0.35, 1);
      gl.enable(gl.DEPTH_TEST);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.useProgram(this.program!);

      // The chase view: the car's frame holds its position in the fourth column, and it drives along
      // minus its third column. The eye is 8 m behind and 4 m above it, looking 4 m ahead of it.
      const f = this.game!.player.frame;
      const position = vec3.fromValues(f[12], f[13], f[14]);
      const forward = vec3.fromValues(-f[8], -f[9], -f[10]);
      const eye = vec3.scaleAndAdd(vec3.create(), position, forward, -8);
      eye[1] += 4;
      const target = vec3.scaleAndAdd(vec3.create(), position, forward, 4);
      const view = mat4.lookAt(mat4.create(), eye, target, [0, 1, 0]);
      const projection = mat4.perspective(mat4.create(), Math.PI / 3, width / height, 0.5, 3000);
      mat4.multiply(this.viewProjection!, projection, view);
      // TODO (exercise): the photographer of client 4.2, standing at `this.game.race.photoPosition`.

      gl.uniformMatrix4fv(this.uniforms!.modelViewProjection, false, this.viewProjection!);
      gl.uniform4f(this.uniforms!.color, 0.95, 0.95, 0.95, 1);
      for (const curb of this.curbs!) {
        gl.bindVertexArray(curb.vertexArray);
        gl.drawArrays(gl.LINE_LOOP, 0, curb.count);
      }
      for (const opponent of Object.values(this.game!.opponents)) this.drawCar!(opponent, [0.2, 0.4, 1, 1]);
      this.drawCar!(this.game!.player, [1, 0.1, 0.1, 1]);
      gl.bindVertexArray(null);
    },

    /** One mesh with the stack's top as its model matrix. */
    drawMesh(mesh, color) {
      const gl = this.ui!.gl;
      const modelViewProjection = mat4.multiply(mat4.create(), this.viewProjection!, this.stack!.top);
      gl.uniformMatrix4fv(this.uniforms!.modelViewProjection, false, modelViewProjection);
      gl.uniform4f(this.uniforms!.color, color[0], color[1], color[2], color[3]);
      gl.bindVertexArray(mesh.vertexArray);
      gl.drawElements(gl.TRIANGLES, mesh.count, mesh.indexType, 0);
    },

    /** The car as a hierarchy: the body in the car's frame, each wheel pushed, placed and popped. */
    drawCar(car, color) {
      const stack = this.stack!;
      stack.load(car.frame);
      stack.push();
      // 2 m wide, 1 m high, 4 m long, its bottom 0.3 m above the road.
      stack.translate([0, 0.8, 0]);
      stack.scale([1, 0.5, 2]);
      this.drawMesh!(this.box!, color);
      stack.pop();
      for (const [x, z] of [
        [-1, -1.3],
        [1, -1.3],
        [-1, 1.3],
        [1, 1.3],
      ]) {
        stack.push();
        // The cylinder's axis is y: lay it along x, 0.3 m in radius and 0.3 m wide, centred on the hub.
        stack.translate([x, 0.3, z]);
        stack.rotate(Math.PI / 2, [0, 0, 1]);
        stack.scale([0.3, 0.15, 0.3]);
        stack.translate([0, -1, 0]);
        // TODO (exercise): spin the wheels with the car's speed, and steer the front ones.
        this.drawMesh!(this.wheel!, [0.15, 0.15, 0.15, 1]);
        stack.pop();
      }
    },
  };
  return client;
}
