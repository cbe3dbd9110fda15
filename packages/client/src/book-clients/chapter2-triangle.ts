/**
 * Chapter 2's first WebGL program (one triangle; not the book's client 2.0, which drives a
 * triangle-shaped car: docs/chapters.md) in the book's own shape: one object whose handlers the
 * framework calls. `onInitialize` makes the buffers and the shader, `onAnimate` asks for a draw,
 * `onDraw` clears and draws one triangle with a colour per vertex. Plain WebGL2 calls, as a learner
 * would write them (the book used SpiderGL; the calls are the ones it wraps).
 */
import type { NvmcClient } from '../nvmc-client';

const vertexShaderSource = `#version 300 es
in vec2 aPosition;
in vec3 aColor;
out vec3 vColor;
void main() {
  vColor = aColor;
  gl_Position = vec4(aPosition, 0.0, 1.0);
}`;

const fragmentShaderSource = `#version 300 es
precision mediump float;
in vec3 vColor;
out vec4 fragColor;
void main() {
  fragColor = vec4(vColor, 1.0);
}`;

/** Compiles one shader; a compile error names the stage and carries the driver's log. */
function compile(gl: WebGL2RenderingContext, type: number, source: string, stage: string): WebGLShader {
  const shader = gl.createShader(type);
  if (!shader) throw new Error(`book client chapter2-triangle: gl.createShader(${stage}) failed`);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS))
    throw new Error(
      `book client chapter2-triangle: the ${stage} shader does not compile:\n${gl.getShaderInfoLog(shader)}`,
    );
  return shader;
}

interface TriangleClient extends NvmcClient {
  program?: WebGLProgram;
  vertexArray?: WebGLVertexArrayObject;
}

export function createTriangleClient(): NvmcClient {
  const client: TriangleClient = {
    onInitialize() {
      const gl = this.ui!.gl;
      const program = gl.createProgram();
      gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, vertexShaderSource, 'vertex'));
      gl.attachShader(program, compile(gl, gl.FRAGMENT_SHADER, fragmentShaderSource, 'fragment'));
      gl.linkProgram(program);
      if (!gl.getProgramParameter(program, gl.LINK_STATUS))
        throw new Error(
          `book client chapter2-triangle: the program does not link:\n${gl.getProgramInfoLog(program)}`,
        );
      this.program = program;

      // x, y in clip space, then r, g, b: the book's triangle, one corner red, one green, one blue.
      const vertices = new Float32Array([-0.5, -0.5, 1, 0, 0, 0.5, -0.5, 0, 1, 0, 0.0, 0.5, 0, 0, 1]);
      const buffer = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, vertices, gl.STATIC_DRAW);
      const vertexArray = gl.createVertexArray();
      gl.bindVertexArray(vertexArray);
      const stride = 5 * Float32Array.BYTES_PER_ELEMENT;
      const position = gl.getAttribLocation(program, 'aPosition');
      gl.enableVertexAttribArray(position);
      gl.vertexAttribPointer(position, 2, gl.FLOAT, false, stride, 0);
      const color = gl.getAttribLocation(program, 'aColor');
      gl.enableVertexAttribArray(color);
      gl.vertexAttribPointer(color, 3, gl.FLOAT, false, stride, 2 * Float32Array.BYTES_PER_ELEMENT);
      gl.bindVertexArray(null);
      this.vertexArray = vertexArray;
      this.log!('chapter 2: one triangle, a colour per vertex');
    },

    onAnimate() {
      this.ui!.postDrawEvent();
    },

    onDraw() {
      const gl = this.ui!.gl;
      gl.viewport(0, 0, this.ui!.width, this.ui!.height);
      gl.clearColor(0.2, 0.2, 0.2, 1);
      gl.clear(gl.COLOR_BUFFER_BIT);
      gl.useProgram(this.program!);
      gl.bindVertexArray(this.vertexArray!);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      gl.bindVertexArray(null);
    },
  };
  return client;
}
