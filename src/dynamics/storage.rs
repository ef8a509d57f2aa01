//! Where the per-body arrays of a model and of a workspace live: on the stack, sized by a
//! const generic ([`Stack<N>`], allocation-free, `no_std`), or on the heap, sized once at
//! run time ([`Heap`], behind `std`).
//!
//! Every algorithm is written once over slices of these buffers; [`Chain<T, S>`] and the
//! algorithms' workspaces are generic over `S`, so the fixed-size and the run-time path run
//! the same code (Pinocchio's `Model`/`Data` split, with the sizes chosen by the storage).
//!
//! [`Chain<T, S>`]: super::Chain

/// A family of buffers of `n` elements each. Sealed: the crate's [`Stack<N>`] and
/// [`Heap`] are the two implementations.
pub trait Storage: sealed::Sealed + Sized + 'static {
    /// A buffer of elements `E`.
    type Buf<E: Copy>: AsRef<[E]> + AsMut<[E]> + Clone;

    /// A buffer of n × n elements `E`, row after row.
    type Square<E: Copy>: AsRef<[E]> + AsMut<[E]> + Clone;

    /// The size fixed by the type (`Some(N)` for [`Stack<N>`]), `None` for run-time sizes.
    const FIXED: Option<usize>;

    /// A buffer of `n` copies of `fill`. For [`Stack<N>`], `n` is N.
    fn buf<E: Copy>(n: usize, fill: E) -> Self::Buf<E>;

    /// A buffer of `n` × `n` copies of `fill`.
    fn square<E: Copy>(n: usize, fill: E) -> Self::Square<E>;
}

mod sealed {
    pub trait Sealed {}
    impl<const N: usize> Sealed for super::Stack<N> {}
    #[cfg(feature = "std")]
    impl Sealed for super::Heap {}
}

/// Stack storage of N elements per buffer (`[E; N]`): the fixed-size path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stack<const N: usize>;

impl<const N: usize> Storage for Stack<N> {
    type Buf<E: Copy> = [E; N];
    type Square<E: Copy> = SquareArray<E, N>;
    const FIXED: Option<usize> = Some(N);

    #[inline(always)]
    fn buf<E: Copy>(_n: usize, fill: E) -> [E; N] {
        [fill; N]
    }

    #[inline(always)]
    fn square<E: Copy>(_n: usize, fill: E) -> SquareArray<E, N> {
        SquareArray([[fill; N]; N])
    }
}

/// N × N elements on the stack, seen as one slice of rows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SquareArray<E, const N: usize>([[E; N]; N]);

impl<E, const N: usize> AsRef<[E]> for SquareArray<E, N> {
    #[inline(always)]
    fn as_ref(&self) -> &[E] {
        self.0.as_flattened()
    }
}

impl<E, const N: usize> AsMut<[E]> for SquareArray<E, N> {
    #[inline(always)]
    fn as_mut(&mut self) -> &mut [E] {
        self.0.as_flattened_mut()
    }
}

/// Heap storage sized at run time (`Vec<E>`): the run-time-DOF path. Buffers are
/// allocated once, when the model or its workspace is built.
#[cfg(feature = "std")]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Heap;

#[cfg(feature = "std")]
impl Storage for Heap {
    type Buf<E: Copy> = std::vec::Vec<E>;
    type Square<E: Copy> = std::vec::Vec<E>;
    const FIXED: Option<usize> = None;

    fn buf<E: Copy>(n: usize, fill: E) -> std::vec::Vec<E> {
        std::vec![fill; n]
    }

    fn square<E: Copy>(n: usize, fill: E) -> std::vec::Vec<E> {
        std::vec![fill; n * n]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both storages hand out n × n elements row after row, and a write through the
    /// mutable slice is what the shared one reads.
    #[test]
    fn squares_are_n_by_n_slices_of_rows() {
        fn check<S: Storage>(n: usize) {
            let mut sq = S::square(n, 0u32);
            assert_eq!(sq.as_ref().len(), n * n);
            for (k, x) in sq.as_mut().iter_mut().enumerate() {
                *x = k as u32;
            }
            assert!(sq.as_ref().iter().enumerate().all(|(k, &x)| x == k as u32));
            assert_eq!(S::buf(n, 7u8).as_ref(), std::vec![7u8; n].as_slice());
        }
        check::<Stack<3>>(3);
        check::<Heap>(3);
        // [[E; N]; N] is row-major: element (i, j) at i·N + j.
        let mut sq = Stack::<2>::square(2, 0);
        sq.as_mut()[1] = 5;
        assert_eq!(sq, SquareArray([[0, 5], [0, 0]]));
    }
}
