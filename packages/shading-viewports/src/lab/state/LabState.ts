import type { ShadingModel } from '../../models/shadingModels';
import type { ShaderBindings } from '../../props/bindingVocabulary';

/** The two conventions a lab's starters are written in: the course's own names (GLSL ES 3.00) or three's. */
export type LabConvention = 'course' | 'three';

/** One model's two sources as the student typed them. */
export interface LabSources {
  vertexShader: string;
  fragmentShader: string;
}

/** The scene every picture of the lab shows (the component's props of the same names). */
export interface LabScene {
  /** A built-in mesh name or a URL. */
  mesh: string;
  light: { position: [number, number, number]; color: string };
  /** A preset name, or the four terms as CSS colours and a shininess. */
  material: string | { ambient: string; diffuse: string; specular: string; shininess: number };
  zoom: number;
  /** A quaternion [x, y, z, w]. */
  rotation: [number, number, number, number];
  /** Size of each picture in CSS pixels. */
  width: number;
  height: number;
  /**
   * `'colors'`: the mesh's vertex colours blended across each triangle (the slides' interpolation demo; nothing of the
   * student's is drawn, and there is no verdict); default `'triangles'`: the student's programs.
   */
  mode?: 'triangles' | 'colors';
}

/** Everything a share link or a hand-in carries: the sources, the bindings, the scene. */
export interface LabState {
  /** The format of this object; a link of another version is refused with a sentence. */
  version: 1;
  /** The models the student writes, in order. */
  models: ShadingModel[];
  sources: Partial<Record<ShadingModel, LabSources>>;
  /** The program's own names → the package's values, one table for every model (as a submission's bindings.json). */
  bindings: ShaderBindings;
  convention: LabConvention;
  scene: LabScene;
  /** The open tab, e.g. `'phong.fragment'`. */
  tab: string;
  /** The grading config the lab was opened with, if any (its scenes and tolerances apply). */
  configUrl: string | null;
  /** The config scene shown (its index), when a config is loaded. */
  sceneIndex: number;
}
