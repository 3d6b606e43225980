//! `/api/render` on a farm (`sahne serve --nats`): the scene sent is checked here, as always
//! (its paths, its limits, a build with the files sent), then rendered by the farm's workers
//! as one task whose files are the scene and what came with it; the answer is the picture that
//! this server would have rendered, to the bit.

use std::sync::Arc;

use sahne_batch::bundle::Bundle;
use sahne_batch::farm::{run_tasks, task_id, Farm, FarmTask};
use sahne_batch::task::{Kind, Shot, TaskError, TaskSpec};
use sahne_io::AssetResolver;

use crate::engine::Ticket;
use crate::error::ApiError;
use crate::input::{InputFormat, SceneInput};
use crate::prepare::{build, RenderQuery};
use crate::AppState;

/// The picture of `input` made by the farm, encoded as PNG (or EXR).
pub(crate) async fn render(
    state: &AppState,
    farm: &Farm,
    ticket: Ticket,
    input: SceneInput,
    q: RenderQuery,
    exr: bool,
) -> Result<Vec<u8>, ApiError> {
    let limits = state.limits.clone();
    // checked and its files gathered on the render pool, within the server's limits
    let (spec, bundle) =
        state.engine.run(ticket, move |_| Some(task(&input, &q, &limits))).await??;
    let unavailable = |e: sahne_batch::farm::FarmError| {
        ApiError::internal(&format!("the farm could not render the scene: {e}"))
    };
    for (_, bytes) in bundle.files() {
        farm.put_asset(bytes).await.map_err(unavailable)?;
    }
    let t = FarmTask { job: "serve".into(), id: task_id(&spec, &None), spec, band: None };
    let mut outcome = None;
    let sent = run_tasks(farm, vec![t], |_, r| outcome = Some(r));
    tokio::time::timeout(state.engine.max_time(), sent)
        .await
        .map_err(|_| state.engine.timeout_error())?
        .map_err(unavailable)?;
    let sums = match outcome {
        Some(Ok(s)) => s,
        Some(Err(TaskError::Input(m))) => return Err(ApiError::bad_request("bad_scene", m)),
        Some(Err(TaskError::Other(m))) => return Err(ApiError::internal(&m)),
        None => return Err(ApiError::internal("the farm gave no answer")),
    };
    let format = if exr { sahne_io::ImageFormat::Exr } else { sahne_io::ImageFormat::Png };
    sahne_batch::sums::assemble(&[sums], format).map_err(|e| ApiError::internal(&e))
}

/// The task of a sent scene, once it is known to build: the scene's text and the files sent,
/// by hash, and the query's settings.
fn task(
    input: &SceneInput,
    q: &RenderQuery,
    limits: &crate::config::Limits,
) -> Result<(TaskSpec, Bundle), ApiError> {
    let (built, _) = build(input, q, limits)?;
    drop(built);
    let (main, text) = match input.format {
        InputFormat::Scene(sahne_scene::Format::Toml) => ("scene.toml", input.text.clone()),
        InputFormat::Scene(sahne_scene::Format::Json) => ("scene.json", input.text.clone()),
        // the workers read Sahne's format: the converted scene goes to them as TOML
        InputFormat::Pov => {
            let desc = crate::prepare::prepare(input, q, limits)?.desc;
            let text = toml::to_string(&desc).map_err(|e| {
                ApiError::internal(&format!("a converted POV-Ray scene is not TOML: {e}"))
            })?;
            ("scene.toml", text)
        }
    };
    let mut bundle = Bundle::new();
    bundle.insert(main, Arc::new(text.into_bytes()));
    for name in input.assets.names() {
        let bytes = input.assets.load(name).map_err(|e| ApiError::internal(&e.to_string()))?;
        bundle.insert(name.clone(), Arc::new(bytes));
    }
    let shot = Shot {
        width: q.width,
        height: q.height,
        samples: q.samples,
        seed: q.seed,
        ..Default::default()
    };
    let spec = TaskSpec { kind: Kind::Scene, main: main.into(), files: bundle.hashes(), shot };
    Ok((spec, bundle))
}
