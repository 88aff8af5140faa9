import {
  BufferGeometry,
  GLSL1,
  GLSL3,
  RawShaderMaterial,
  ShaderMaterial,
  type Camera,
  type IUniform,
  type Object3D,
  type Scene,
  type WebGLRenderer,
} from 'three';
import { SHADING_MODEL_LABELS, customModel, type ShadingModel } from '../models/shadingModels';
import type { OwnUniformValue, UniformDeclaration } from '../models/ModelDefinition';
import { checkOwnDeclarations } from './checkOwnUniforms';
import { createOwnUniforms, writeOwnUniforms } from './ownUniformObjects';
import type { NormalMatrixMode } from '../props/resolveProps';
import type { ShadingUniforms } from '../props/uniformTable';
import { createBoundUniform, type BoundUniform } from './boundUniforms';
import { checkBindings, type ActiveVariable, type BindingPlan, type ProgramInterface } from './checkBindings';
import type { PreparedShader } from './studentShaders';
import { ShaderBindingError } from './ShaderBindingError';
import { placeByName } from './placeProblems';

/** The part of three's per-material record that says which program a material was compiled to. */
interface MaterialProperties {
  currentProgram?: { program: WebGLProgram; getAttributes(): unknown };
}

/** What a linked program reads, from the driver. */
function readProgramInterface(context: WebGL2RenderingContext, program: WebGLProgram): ProgramInterface {
  const read = (count: number, info: (i: number) => WebGLActiveInfo | null): ActiveVariable[] => {
    const list: ActiveVariable[] = [];
    for (let i = 0; i < count; i++) {
      const active = info(i);
      if (active) list.push({ name: active.name, type: active.type, size: active.size });
    }
    return list;
  };
  return {
    attributes: read(context.getProgramParameter(program, context.ACTIVE_ATTRIBUTES) as number, (i) =>
      context.getActiveAttrib(program, i),
    ),
    uniforms: read(context.getProgramParameter(program, context.ACTIVE_UNIFORMS) as number, (i) =>
      context.getActiveUniform(program, i),
    ),
  };
}

/** The outcome of checking a program against its bindings for one geometry. */
export type BindingCheck = { state: 'unlinked' } | { state: 'failed'; error: ShaderBindingError } | { state: 'ready' };

/**
 * The material of a student program in one canvas: a `ShaderMaterial` for a shader body (three's prefix and our
 * names), or a `RawShaderMaterial` for a complete program, compiled as written (three puts only the `#version` line
 * and two `#define SHADER_*` lines in front). After the program links, its active attributes and uniforms are checked
 * against its bindings; attributes read under other names get a geometry of their own that shares the mesh's
 * attribute objects, and bound uniforms are written before each draw in their own GLSL type.
 */
export class StudentMaterial {
  /** The material the viewport's drawables use. */
  readonly material: ShaderMaterial;
  private readonly shared: ShadingUniforms;
  private plan: BindingPlan | null = null;
  private bound: BoundUniform[] = [];
  private checkedFor: BufferGeometry | null = null;
  private readonly aliased = new Map<BufferGeometry, BufferGeometry>();
  /** The model's own uniforms (a model made by defineShadingModel), declared and as objects of this material. */
  private readonly ownDeclarations: readonly UniformDeclaration[];
  private readonly own: Record<string, IUniform>;

  constructor(
    private readonly model: ShadingModel,
    readonly prepared: PreparedShader,
    shared: ShadingUniforms,
  ) {
    this.shared = shared;
    // The material's own uniforms object, so that bound uniforms can be added to it; ours are the shared objects.
    this.ownDeclarations = customModel(model)?.uniforms ?? [];
    this.own = createOwnUniforms(this.ownDeclarations);
    const uniforms: Record<string, IUniform> = { ...shared, ...this.own };
    const complete = prepared.complete;
    const material = complete
      ? new RawShaderMaterial({
          vertexShader: prepared.vertexShader,
          fragmentShader: prepared.fragmentShader,
          uniforms,
          glslVersion: complete.version === '300 es' ? GLSL3 : complete.version === '100' ? GLSL1 : null,
        })
      : new ShaderMaterial({
          vertexShader: prepared.vertexShader,
          fragmentShader: prepared.fragmentShader,
          uniforms,
          glslVersion: GLSL3,
        });
    material.name = `shading-viewports/${model}`;
    material.toneMapped = false;
    material.polygonOffsetFactor = 1;
    material.polygonOffsetUnits = 1;
    // WebGL prefers attribute 0 enabled: give it the attribute that reads the positions.
    const positionAlias = Object.entries(prepared.bindings?.attributes ?? {}).find(
      ([, source]) => source === 'position',
    )?.[0];
    if (positionAlias) material.index0AttributeName = positionAlias;
    this.material = material;
  }

  /** Writes the model's own uniforms: the values given (the `uniforms` prop's for the model), else the declared ones. */
  writeOwn(values: Readonly<Record<string, OwnUniformValue>> | undefined): void {
    writeOwnUniforms(this.own, this.ownDeclarations, values);
  }

  /** True while the program has not been checked for the mesh geometry it draws now. */
  needsCheck(geometry: BufferGeometry): boolean {
    return this.checkedFor !== geometry;
  }

  /**
   * Compiles `drawable` without drawing, lets three report a failed link through `renderer.debug.onShaderError`, and
   * checks a linked program against the bindings for the mesh `geometry` the drawable shows.
   */
  check(
    renderer: WebGLRenderer,
    drawable: Object3D,
    geometry: BufferGeometry,
    camera: Camera,
    scene: Scene,
  ): BindingCheck {
    renderer.compile(drawable, camera, scene);
    const program = (renderer.properties.get(this.material) as MaterialProperties).currentProgram;
    if (!program) return { state: 'unlinked' };
    // three reads the link status on first use and reports a failure through debug.onShaderError.
    program.getAttributes();
    const context = renderer.getContext() as WebGL2RenderingContext;
    if (!context.getProgramParameter(program.program, context.LINK_STATUS)) return { state: 'unlinked' };
    const found = checkBindings(
      readProgramInterface(context, program.program),
      this.prepared.bindings,
      new Set(Object.keys(geometry.attributes)),
      Object.fromEntries(this.ownDeclarations.map((u) => [u.name, u])),
    );
    const { plan } = found;
    const label = SHADING_MODEL_LABELS[this.model] ?? this.model;
    const problems = [...checkOwnDeclarations(label, this.ownDeclarations, this.prepared.original), ...found.problems];
    this.checkedFor = geometry;
    if (problems.length > 0) {
      // Each problem on the line of the student's own text that declares its attribute or uniform.
      const placed = placeByName(problems, this.prepared.original);
      return { state: 'failed', error: new ShaderBindingError(this.model, placed) };
    }
    this.install(plan);
    return { state: 'ready' };
  }

  private install(plan: BindingPlan): void {
    if (this.plan && JSON.stringify(this.plan) === JSON.stringify(plan)) return;
    this.plan = plan;
    const uniforms = this.material.uniforms;
    for (const old of this.bound) delete uniforms[old.name];
    this.bound = plan.uniforms.map(createBoundUniform);
    // Added to the object three already holds, before the first draw reads the list of uniforms to upload.
    for (const entry of this.bound) uniforms[entry.name] = entry.uniform;
    this.material.defaultAttributeValues = { ...this.material.defaultAttributeValues, ...plan.attributeConstants };
    this.releaseAliases();
  }

  /** The geometry to draw for the mesh's `geometry`: itself, or one that also holds its attributes under the program's names. */
  geometryFor(geometry: BufferGeometry): BufferGeometry {
    const aliases = Object.entries(this.plan?.aliases ?? {});
    if (aliases.length === 0) return geometry;
    let aliased = this.aliased.get(geometry);
    if (!aliased) {
      aliased = new BufferGeometry();
      for (const [name, attribute] of Object.entries(geometry.attributes)) aliased.setAttribute(name, attribute);
      for (const [name, source] of aliases) {
        const attribute = geometry.getAttribute(source);
        if (attribute) aliased.setAttribute(name, attribute);
      }
      aliased.setIndex(geometry.getIndex());
      aliased.drawRange = geometry.drawRange;
      aliased.boundingSphere = geometry.boundingSphere;
      aliased.boundingBox = geometry.boundingBox;
      this.aliased.set(geometry, aliased);
    }
    return aliased;
  }

  /** Writes the bound uniforms for the draw of `object` seen by `camera`. */
  beforeDraw(object: Object3D, camera: Camera, normalMatrix: NormalMatrixMode): void {
    for (const entry of this.bound) entry.write({ object, camera, uniforms: this.shared, normalMatrix });
  }

  /** Lets go of a geometry made for aliases without freeing the mesh's buffers it shares: only its own record goes. */
  private releaseAliases(): void {
    for (const aliased of this.aliased.values()) {
      for (const name of Object.keys(aliased.attributes)) aliased.deleteAttribute(name);
      aliased.setIndex(null);
      aliased.dispose();
    }
    this.aliased.clear();
  }

  /** Frees the material and the alias geometries (never the mesh's own buffers). */
  dispose(): void {
    this.releaseAliases();
    this.material.dispose();
  }
}
