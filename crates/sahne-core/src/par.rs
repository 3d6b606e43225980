//! Data parallelism that front ends and loaders share: on all threads of the current rayon pool
//! with the `parallel` feature, in order on the calling thread without it (WebAssembly, where
//! workers share the work at a coarser grain).

/// `f` applied to every item, results in the items' order.
pub fn map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync + Send) -> Vec<R> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        items.par_iter().map(f).collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        items.iter().map(f).collect()
    }
}

/// `f(i)` for every `i` in `0..n`, in order.
pub fn map_indices<R: Send>(n: usize, f: impl Fn(usize) -> R + Sync + Send) -> Vec<R> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        (0..n).into_par_iter().map(f).collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        (0..n).map(f).collect()
    }
}

/// `f(index, chunk)` on every `size`-long chunk of `data` (the last one may be shorter).
pub fn for_each_chunk_mut<T: Send>(
    data: &mut [T],
    size: usize,
    f: impl Fn(usize, &mut [T]) + Sync + Send,
) {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        data.par_chunks_mut(size.max(1)).enumerate().for_each(|(i, c)| f(i, c));
    }
    #[cfg(not(feature = "parallel"))]
    {
        data.chunks_mut(size.max(1)).enumerate().for_each(|(i, c)| f(i, c));
    }
}

/// Moves the items of `src` to the end of `dst`, on all threads: the copy, and the first
/// writes to `dst`'s fresh pages, are shared out.
pub fn append<T: Send>(dst: &mut Vec<T>, src: Vec<T>) {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        dst.par_extend(src.into_par_iter().with_min_len(4096));
    }
    #[cfg(not(feature = "parallel"))]
    {
        let mut src = src;
        dst.append(&mut src);
    }
}

/// Drops the items of `v` on all threads (a million objects with strings of their own take
/// tens of milliseconds to free on one).
pub fn drop_vec<T: Send>(v: Vec<T>) {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        v.into_par_iter().with_min_len(4096).for_each(drop);
    }
    #[cfg(not(feature = "parallel"))]
    drop(v);
}

/// How many threads [`map`] spreads work over.
pub fn threads() -> usize {
    #[cfg(feature = "parallel")]
    {
        rayon::current_num_threads()
    }
    #[cfg(not(feature = "parallel"))]
    {
        1
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn map_keeps_the_order_of_the_items() {
        let v: Vec<u32> = (0..10_000).collect();
        let squares = super::map(&v, |x| x * x);
        assert!(squares.iter().enumerate().all(|(i, &s)| s == (i * i) as u32));
        assert!(super::threads() >= 1);
        assert_eq!(super::map_indices(5, |i| i * 10), vec![0, 10, 20, 30, 40]);
    }

    #[test]
    fn append_keeps_the_order() {
        let mut a: Vec<u32> = (0..10).collect();
        super::append(&mut a, (10..100_000).collect());
        assert!(a.iter().enumerate().all(|(i, &x)| x == i as u32));
    }

    #[test]
    fn drop_vec_drops_every_item() {
        let counter = std::sync::Arc::new(());
        super::drop_vec(vec![counter.clone(); 10_000]);
        assert_eq!(std::sync::Arc::strong_count(&counter), 1);
    }

    #[test]
    fn every_chunk_is_visited_once_with_its_index() {
        let mut v = vec![0usize; 1003];
        super::for_each_chunk_mut(&mut v, 10, |i, c| c.iter_mut().for_each(|x| *x += i + 1));
        assert!(v.iter().enumerate().all(|(k, &x)| x == k / 10 + 1));
    }
}
