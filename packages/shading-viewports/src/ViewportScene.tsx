import { useFrame, useThree } from '@react-three/fiber';
import { useEffect, useLayoutEffect, useMemo } from 'react';
import { BufferGeometry, Color, GLSL3, Group, LineSegments, Mesh, PerspectiveCamera, Points, ShaderMaterial } from 'three';
import type { ShadingState, ShadingStore } from './createShadingStore';
import { SHADER_SOURCES } from './shaderSources';
import type { ShadingModel } from './shadingModels';
import { RENDER_MODES, type RenderMode } from './modeGeometry';
import type { ShadingUniforms } from './shadingUniforms';

/** Props of the scene inside one viewport's canvas. */
export interface ViewportSceneProps {
  /** The shading model this canvas draws with. */
  model: ShadingModel;
  /** The viewport's position from the left, which picks its rotation in the store. */
  slot: number;
  /** The instance's store. */
  store: ShadingStore;
  /** The instance's shared uniforms. */
  uniforms: ShadingUniforms;
  /** Called after each frame with the store version the frame showed. */
  onDrawn: (slot: number, version: number) => void;
}

/**
 * The contents of one canvas: the shared geometry under this viewport's rotation, drawn with this model's
 * `ShaderMaterial`. Everything is written imperatively from the store, and a frame is requested only when the store
 * changes, so sliders and drags never re-render React.
 */
export function ViewportScene({ model, slot, store, uniforms, onDrawn }: ViewportSceneProps) {
  const gl = useThree((three) => three.gl);
  const camera = useThree((three) => three.camera);
  const invalidate = useThree((three) => three.invalidate);

  const { group, scaleGroup, drawables, material } = useMemo(() => {
    const shaderMaterial = new ShaderMaterial({ ...SHADER_SOURCES[model], uniforms, glslVersion: GLSL3 });
    shaderMaterial.name = `shading-viewports/${model}`;
    // The shaders write final colours: no tone mapping and no output colour conversion.
    shaderMaterial.toneMapped = false;
    // One object per render mode, all drawing the shared geometries with this canvas's material.
    const byMode: Record<RenderMode, Mesh<BufferGeometry> | LineSegments<BufferGeometry> | Points<BufferGeometry>> = {
      triangles: new Mesh(new BufferGeometry(), shaderMaterial),
      lines: new LineSegments(new BufferGeometry(), shaderMaterial),
      points: new Points(new BufferGeometry(), shaderMaterial),
    };
    // rotation (per viewport) ∘ scale (the `scale` prop) ∘ normalisation (on each drawable)
    const rotationGroup = new Group();
    const userScale = new Group();
    rotationGroup.add(userScale);
    for (const drawable of Object.values(byMode)) {
      drawable.visible = false;
      userScale.add(drawable);
    }
    return { group: rotationGroup, scaleGroup: userScale, drawables: byMode, material: shaderMaterial };
  }, [model, uniforms]);

  // The material is this canvas's own; the shared geometry is disposed by its owner, once, for all canvases.
  useEffect(() => () => material.dispose(), [material]);

  useLayoutEffect(() => {
    const clearColor = new Color();
    let defines = '';
    const sync = (state: ShadingState) => {
      for (const mode of RENDER_MODES) {
        const drawable = drawables[mode];
        const geometry = state.mesh && (mode === 'triangles' ? state.mesh.geometry : state.mesh[mode]);
        drawable.visible = mode === state.mode && !!geometry;
        if (!geometry || !state.mesh) continue;
        drawable.geometry = geometry;
        drawable.scale.setScalar(state.mesh.scale);
        drawable.position.copy(state.mesh.center).multiplyScalar(-state.mesh.scale);
      }
      const wanted: Record<string, string> = {};
      if (state.mode !== 'triangles') wanted.NO_FACES = '';
      if (state.normalMatrix === 'model-view') wanted.NAIVE_NORMAL_MATRIX = '';
      const key = Object.keys(wanted).join(',');
      if (key !== defines) {
        defines = key;
        material.defines = wanted;
        material.needsUpdate = true;
      }
      scaleGroup.scale.copy(state.scale);
      group.quaternion.copy(state.rotations[slot] ?? group.quaternion.identity());
      if (camera instanceof PerspectiveCamera && camera.zoom !== state.zoom) {
        camera.zoom = state.zoom;
        camera.updateProjectionMatrix();
      }
      // Colour values are taken as written: the canvas is linear, so three converts nothing.
      gl.setClearColor(clearColor.setRGB(...state.background), 1);
    };
    sync(store.getState());
    invalidate();
    return store.subscribe((state, previous) => {
      if (state.version === previous.version) return;
      sync(state);
      invalidate();
    });
  }, [store, slot, drawables, scaleGroup, group, material, camera, gl, invalidate]);

  // Priority 1 takes over rendering, so the frame can report which version of the store it drew.
  useFrame((three) => {
    three.gl.render(three.scene, three.camera);
    onDrawn(slot, store.getState().version);
  }, 1);

  return <primitive object={group} dispose={null} />;
}
