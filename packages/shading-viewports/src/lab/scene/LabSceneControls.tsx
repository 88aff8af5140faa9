import type { Dispatch, SetStateAction } from 'react';
import { MATERIAL_PRESET_NAMES, PRIMITIVE_NAMES } from '../../index';
import type { LabConfig } from '../state/labConfig';
import { sceneFromConfig } from '../state/sceneFromConfig';
import type { LabState } from '../state/LabState';

export interface LabSceneControlsProps {
  state: LabState;
  config: LabConfig | null;
  onChange: Dispatch<SetStateAction<LabState>>;
}

/** The scene's controls, for every picture at once: a config's scenes, the light, the material, the zoom, the turn. */
export function LabSceneControls({ state, config, onChange: setState }: LabSceneControlsProps) {
  const setScene = (change: Partial<LabState['scene']>) =>
    setState((old) => ({ ...old, scene: { ...old.scene, ...change } }));
  const light = state.scene.light;
  const material = typeof state.scene.material === 'string' ? state.scene.material : 'custom';
  return (
    <div className="sv-lab-scene" role="group" aria-label="Scene">
      {config && config.scenes.length > 0 && (
        <label>
          scene
          <select
            data-lab-control="scene"
            value={state.sceneIndex}
            onChange={(event) => {
              const index = Number(event.target.value);
              setState((old) => ({ ...old, sceneIndex: index, scene: sceneFromConfig(config, index, old.scene) }));
            }}
          >
            {config.scenes.map((s, i) =>
              // A hidden scene is graded but shown to students only after the due date: not in the lab either.
              s.hidden ? null : (
                <option key={s.name} value={i}>
                  {s.name}
                </option>
              ),
            )}
          </select>
        </label>
      )}
      <label>
        mesh
        <select
          data-lab-control="mesh"
          value={state.scene.mesh}
          onChange={(event) => setScene({ mesh: event.target.value })}
        >
          {!PRIMITIVE_NAMES.includes(state.scene.mesh) && (
            <option value={state.scene.mesh}>{state.scene.mesh.replace(/^.*\//, '')}</option>
          )}
          {PRIMITIVE_NAMES.map((name) => (
            <option key={name} value={name}>
              {name}
            </option>
          ))}
        </select>
      </label>
      <label>
        draw
        <select
          value={state.scene.mode ?? 'triangles'}
          onChange={(event) => setScene({ mode: event.target.value === 'colors' ? 'colors' : undefined })}
          data-lab-mode=""
        >
          <option value="triangles">your shaders</option>
          <option value="colors">vertex colours, interpolated (the slides' demo)</option>
        </select>
      </label>
      {(['x', 'y', 'z'] as const).map((axis, i) => (
        <label key={axis}>
          light {axis}
          <input
            type="range"
            min={-10}
            max={10}
            step={0.1}
            value={light.position[i]}
            onChange={(event) => {
              const position = [...light.position] as [number, number, number];
              position[i] = Number(event.target.value);
              setScene({ light: { ...light, position } });
            }}
          />
          <output>{light.position[i]?.toFixed(1)}</output>
        </label>
      ))}
      <label>
        light colour
        <input
          type="color"
          value={/^#[0-9a-f]{6}$/i.test(light.color) ? light.color : '#ffffff'}
          onChange={(event) => setScene({ light: { ...light, color: event.target.value } })}
        />
      </label>
      <label>
        material
        <select
          data-lab-control="material"
          value={material}
          onChange={(event) => setScene({ material: event.target.value })}
        >
          {material === 'custom' && <option value="custom">custom (from the config)</option>}
          {MATERIAL_PRESET_NAMES.map((name) => (
            <option key={name} value={name}>
              {name}
            </option>
          ))}
        </select>
      </label>
      <label>
        zoom
        <input
          type="range"
          min={0.25}
          max={4}
          step={0.01}
          value={state.scene.zoom}
          onChange={(event) => setScene({ zoom: Number(event.target.value) })}
        />
        <output>{state.scene.zoom.toFixed(2)}</output>
      </label>
      <button type="button" onClick={() => setScene({ rotation: [0, 0, 0, 1] })}>
        reset turn
      </button>
    </div>
  );
}
