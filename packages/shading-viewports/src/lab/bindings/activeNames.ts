import { glslTypeName } from '../../programs/checkBindings';
import type { ActiveName, ActiveNames } from './BindingRow';

/** The outcome of compiling and linking a program: its active names, or the driver's logs of what failed. */
export type ActiveNamesResult =
  ({ ok: true } & ActiveNames) | { ok: false; logs: { vertex?: string; fragment?: string; link?: string } };

/**
 * Compiles and links a student's program exactly as written (no prefix, no `#version` of ours) in `gl` and lists its
 * active attributes and uniforms with their GLSL type names (`vec3`, `mat4`, …; an array by its name without `[0]`
 * and its `size`; built-ins such as `gl_VertexID` left out), or returns the compile and link logs when it fails. A
 * name the program declares but never uses is not active: the compiler removes it. Browser only (it needs a
 * WebGL2 context); the program and shaders are deleted before it returns.
 */
export function activeNames(
  gl: WebGL2RenderingContext,
  vertexSource: string,
  fragmentSource: string,
): ActiveNamesResult {
  const compile = (type: number, source: string) => {
    const shader = gl.createShader(type)!;
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    const ok = gl.getShaderParameter(shader, gl.COMPILE_STATUS) as boolean;
    return { shader, log: ok ? null : (gl.getShaderInfoLog(shader) ?? 'the shader did not compile (no log)') };
  };
  const vertex = compile(gl.VERTEX_SHADER, vertexSource);
  const fragment = compile(gl.FRAGMENT_SHADER, fragmentSource);
  const release = (program?: WebGLProgram) => {
    if (program) gl.deleteProgram(program);
    gl.deleteShader(vertex.shader);
    gl.deleteShader(fragment.shader);
  };
  if (vertex.log !== null || fragment.log !== null) {
    release();
    return {
      ok: false,
      logs: {
        ...(vertex.log !== null && { vertex: vertex.log }),
        ...(fragment.log !== null && { fragment: fragment.log }),
      },
    };
  }
  const program = gl.createProgram()!;
  gl.attachShader(program, vertex.shader);
  gl.attachShader(program, fragment.shader);
  gl.linkProgram(program);
  if (!(gl.getProgramParameter(program, gl.LINK_STATUS) as boolean)) {
    const link = gl.getProgramInfoLog(program) ?? 'the program did not link (no log)';
    release(program);
    return { ok: false, logs: { link } };
  }
  const read = (count: number, info: (i: number) => WebGLActiveInfo | null): ActiveName[] => {
    const names: ActiveName[] = [];
    for (let i = 0; i < count; i++) {
      const active = info(i);
      if (!active || active.name.startsWith('gl_')) continue;
      const name = active.name.replace(/\[0\]$/, '');
      names.push(
        active.size > 1
          ? { name, type: glslTypeName(active.type), size: active.size }
          : { name, type: glslTypeName(active.type) },
      );
    }
    return names;
  };
  const attributes = read(gl.getProgramParameter(program, gl.ACTIVE_ATTRIBUTES) as number, (i) =>
    gl.getActiveAttrib(program, i),
  );
  const uniforms = read(gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number, (i) =>
    gl.getActiveUniform(program, i),
  );
  release(program);
  return { ok: true, attributes, uniforms };
}
