//! Running work on threads, on the ground floor of the crate (the BVH
//! build and the renderers both use it): over a rayon pool with the
//! `parallel` feature (on by default), else one after another on the
//! calling thread (the browser build). Blocks get the per-thread state of
//! the thread they run on (the renderers' `TraceContext`) and their results
//! come back in block order, so a picture is the same bytes either way.

/// Threads started once and used for many calls (a picture's bands).
pub struct Pool {
    #[cfg(feature = "parallel")]
    pool: Option<rayon::ThreadPool>,
}

impl Pool {
    /// A pool of `count` threads (at least 1); with no threads to be had (or
    /// without the `parallel` feature) the calling thread does the work.
    pub fn new(count: usize) -> Pool {
        #[cfg(feature = "parallel")]
        {
            Pool {
                pool: rayon::ThreadPoolBuilder::new().num_threads(count.max(1)).build().ok(),
            }
        }
        #[cfg(not(feature = "parallel"))]
        {
            let _ = count;
            Pool {}
        }
    }
}

/// Where to run the blocks.
#[derive(Clone, Copy)]
pub enum Threads<'a> {
    /// On this pool.
    Pool(#[cfg_attr(not(feature = "parallel"), allow(dead_code))] &'a Pool),
    /// On the pool the caller is running in (rayon's global pool otherwise).
    Current,
}

/// `work(state, block)` for every block, in any order on `threads`, each
/// thread with its own `state` made by `init`; the results in block order.
#[cfg(feature = "parallel")]
pub fn map_blocks<S, B, R, F>(threads: Threads<'_>, blocks: &[B], init: fn() -> S, work: F) -> Vec<R>
where
    B: Sync,
    R: Send,
    F: Fn(&mut S, &B) -> R + Sync,
{
    use rayon::prelude::*;
    let run = || {
        blocks
            .par_iter()
            .with_max_len(1)
            .map_init(init, |state, block| work(state, block))
            .collect()
    };
    match threads {
        Threads::Current => run(),
        Threads::Pool(Pool { pool: Some(pool) }) => pool.install(run),
        // No threads could be started: the calling thread does it all (same results).
        Threads::Pool(Pool { pool: None }) => sequential(blocks, init, work),
    }
}

/// `work(state, block)` for every block, on the calling thread.
#[cfg(not(feature = "parallel"))]
pub fn map_blocks<S, B, R, F>(_threads: Threads<'_>, blocks: &[B], init: fn() -> S, work: F) -> Vec<R>
where
    F: Fn(&mut S, &B) -> R,
{
    sequential(blocks, init, work)
}

/// `work` over `blocks` in order with one state.
fn sequential<S, B, R, F>(blocks: &[B], init: fn() -> S, work: F) -> Vec<R>
where
    F: Fn(&mut S, &B) -> R,
{
    let mut state = init();
    blocks.iter().map(|block| work(&mut state, block)).collect()
}

/// `(left(), right())`, side by side on the pool with the `parallel`
/// feature, one after the other without it.
pub fn join<A, B, RA, RB>(left: A, right: B) -> (RA, RB)
where
    A: FnOnce() -> RA + Send,
    B: FnOnce() -> RB + Send,
    RA: Send,
    RB: Send,
{
    #[cfg(feature = "parallel")]
    {
        rayon::join(left, right)
    }
    #[cfg(not(feature = "parallel"))]
    {
        (left(), right())
    }
}
