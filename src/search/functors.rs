//! Functor search between explicit finite categories.
//!
//! # Design
//!
//! A functor is determined by its object map and the images of a generating set of arrows
//! (every arrow is a composite of generators and identities). The search therefore branches
//! only on *steps*: the image of an object, then the images of the generators between objects
//! already placed. Every assignment is propagated through composition: when `F a` becomes
//! known, every composite `b∘a` and `a∘b` with `F b` known gets the image `F b ∘ F a`; a clash
//! with an image already known is a dead end. When every step is placed, every arrow has an
//! image, and every composable pair `(b, a)` was checked at the moment the later of the two
//! got its image, so a leaf *is* a functor (the caller still re-checks it with the core).
//!
//! Pruning before propagation: candidates of a generator `g: x → y` are the arrows
//! `F x → F y` that have the local properties of `g` (isomorphisms go to isomorphisms,
//! idempotents to idempotents, powers of endomorphisms satisfy the same relation, see
//! `super::props`); under the constraints "faithful", "full" and "isomorphism" the hom-set
//! sizes between placed objects must compare (`≤`, `≥`, `=`); in an isomorphism search the
//! colour classes of [`super::invariants`] must match.
//!
//! Constraints: fixed images of objects and arrows (placed before the search, then
//! propagated), full, faithful, bijective on objects, isomorphism (bijective on objects and
//! arrows), sections `s` of a given `P` (`P ∘ s = Id`: every image is chosen in the fibre of
//! `P`).
//!
//! # Arguments, Returns, Complexity
//!
//! [`search`] takes two checked categories, the constraints, a budget and a visitor called with
//! each functor found (return `false` to stop). Every functor is re-checked by the kernel
//! ([`crate::core::check_functor`]) before the visitor sees it, and a `section_of` constraint is
//! checked to be a functor first. It returns the statistics, or a [`SearchError`]: the
//! constraint is not a functor, or (an internal error) a functor found fails the re-check.
//! The worst case is exponential in the number of steps (there may be that many functors);
//! each node costs the propagation of the arrows it determines, `O(in + out degree)` each.
//!
//! # Example
//!
//! ```
//! use catcheck::construct::cyclic_group;
//! use catcheck::search::{functors::{search, Constraints}, Budget};
//! let (z4, z6) = (cyclic_group(4).unwrap(), cyclic_group(6).unwrap());
//! let stats = search(&z4, &z6, &Constraints::default(), &Budget::unlimited(), |_| true).unwrap();
//! assert_eq!(stats.found, 2); // gcd(4, 6)
//! ```

use super::budget::{Budget, Completion, SearchStats};
use super::error::SearchError;
use super::props::{arrow_props, ArrowProps};
use crate::core::{
    check_functor, check_functor_until, ArrowId, Category, FiniteCategory, Functor, ObjId,
};

const NONE: u32 = u32::MAX;

/// Colour classes that images must respect (an isomorphism-invariant colouring of both
/// categories, computed by [`super::invariants::refine`]).
#[derive(Debug, Clone, Default)]
pub struct Colouring {
    /// Colour of each object of the source.
    pub src_objects: Vec<u64>,
    /// Colour of each arrow of the source.
    pub src_arrows: Vec<u64>,
    /// Colour of each object of the target.
    pub dst_objects: Vec<u64>,
    /// Colour of each arrow of the target.
    pub dst_arrows: Vec<u64>,
}

/// What the functors searched for must satisfy.
#[derive(Debug, Clone, Default)]
pub struct Constraints {
    /// Fixed object images `(x, F x)`.
    pub fix_objects: Vec<(ObjId, ObjId)>,
    /// Fixed arrow images `(a, F a)`.
    pub fix_arrows: Vec<(ArrowId, ArrowId)>,
    /// Surjective on every hom-set.
    pub full: bool,
    /// Injective on every hom-set.
    pub faithful: bool,
    /// Bijective on objects.
    pub bijective_on_objects: bool,
    /// Bijective on objects and on arrows (an isomorphism of categories).
    pub isomorphism: bool,
    /// Only sections of this functor `P: target → source` (`P ∘ F = Id`). [`search`] checks
    /// that `P` is a functor.
    pub section_of: Option<Functor>,
    /// Images must have the same colour.
    pub colours: Option<Colouring>,
}

#[derive(Clone, Copy)]
enum Step {
    Obj(u32),
    Arr(u32),
}

/// The candidates of a frame: a list (arrow steps, fixed objects), or a lazy scan of the target
/// objects of the step's colour class (object steps), so that a frame costs `O(1)` memory and
/// the search structures stay `O(objects + arrows)`.
enum Cands {
    List(Vec<u32>, usize),
    /// A scan of `classes[class]` from position `pos` (not bijective on objects).
    Scan {
        class: u32,
        pos: usize,
    },
    /// A walk of the free objects of a class (bijective on objects): the last object tried, or
    /// the class's head sentinel.
    Free {
        cur: u32,
    },
}

struct Frame {
    step: usize,
    cands: Cands,
    mark: usize,
}

/// Hom-set sizes, stored only where non-empty: `O(objects + arrows)`.
struct HomSizes {
    /// `(x, y) -> |C(x, y)|` for the non-empty hom-sets.
    size: hashbrown::HashMap<(u32, u32), u32>,
    /// For each object, the other objects it has arrows to.
    out: Vec<Vec<u32>>,
    /// For each object, the other objects it has arrows from.
    inc: Vec<Vec<u32>>,
}

impl HomSizes {
    fn new(c: &FiniteCategory) -> Self {
        let mut size = hashbrown::HashMap::new();
        for a in c.arrows() {
            *size.entry((c.dom(a).raw(), c.cod(a).raw())).or_insert(0u32) += 1;
        }
        let mut out = vec![Vec::new(); c.n_objects()];
        let mut inc = vec![Vec::new(); c.n_objects()];
        for &(x, y) in size.keys() {
            if x != y {
                out[x as usize].push(y);
                inc[y as usize].push(x);
            }
        }
        HomSizes { size, out, inc }
    }

    fn get(&self, x: u32, y: u32) -> u32 {
        self.size.get(&(x, y)).copied().unwrap_or(0)
    }
}

#[derive(Clone, Copy)]
enum Trail {
    Obj(u32),
    Arr(u32),
}

struct State<'a> {
    src: &'a FiniteCategory,
    dst: &'a FiniteCategory,
    cons: &'a Constraints,
    sprops: Vec<ArrowProps>,
    dprops: Vec<ArrowProps>,
    shom: Option<HomSizes>,
    dhom: Option<HomSizes>,
    /// Target objects by colour class (one class of all objects without a colouring).
    classes: Vec<Vec<u32>>,
    /// The class of the candidates of each source object (`NONE`: no target object has its
    /// colour).
    src_class: Vec<u32>,
    /// Bijective on objects: a doubly linked list of the free target objects of each class
    /// (nodes `0..n` are the objects, `n + k` the head of class `k`), unlinked while owned.
    next_free: Vec<u32>,
    prev_free: Vec<u32>,
    /// The class of each target object.
    dst_class: Vec<u32>,
    obj: Vec<u32>,
    arr: Vec<u32>,
    owner_obj: Vec<u32>,
    owner_arr: Vec<u32>,
    placed: Vec<u32>,
    trail: Vec<Trail>,
    work: Vec<u32>,
    req_obj: Vec<u32>,
    req_arr: Vec<u32>,
}

impl<'a> State<'a> {
    fn new(src: &'a FiniteCategory, dst: &'a FiniteCategory, cons: &'a Constraints) -> Self {
        let need_hom = cons.full || cons.faithful || cons.isomorphism;
        let (mut classes, mut src_class, mut dst_class) = (Vec::new(), Vec::new(), Vec::new());
        match &cons.colours {
            Some(col) => {
                let mut index = hashbrown::HashMap::new();
                for (y, &c) in col.dst_objects.iter().enumerate() {
                    let k = *index.entry(c).or_insert_with(|| {
                        classes.push(Vec::new());
                        classes.len() as u32 - 1
                    });
                    classes[k as usize].push(y as u32);
                    dst_class.push(k);
                }
                src_class = col
                    .src_objects
                    .iter()
                    .map(|c| index.get(c).copied().unwrap_or(NONE))
                    .collect();
            }
            None => {
                classes.push((0..dst.n_objects() as u32).collect());
                src_class.resize(src.n_objects(), 0);
                dst_class.resize(dst.n_objects(), 0);
            }
        }
        let (mut next_free, mut prev_free) = (Vec::new(), Vec::new());
        if cons.bijective_on_objects || cons.isomorphism {
            let n = dst.n_objects();
            next_free = vec![NONE; n + classes.len()];
            prev_free = vec![NONE; n + classes.len()];
            for (k, members) in classes.iter().enumerate() {
                let head = (n + k) as u32;
                let mut last = head;
                for &y in members {
                    next_free[last as usize] = y;
                    prev_free[y as usize] = last;
                    last = y;
                }
                next_free[last as usize] = head;
                prev_free[head as usize] = last;
            }
        }
        State {
            src,
            dst,
            cons,
            sprops: arrow_props(src),
            dprops: arrow_props(dst),
            shom: need_hom.then(|| HomSizes::new(src)),
            dhom: need_hom.then(|| HomSizes::new(dst)),
            classes,
            src_class,
            next_free,
            prev_free,
            dst_class,
            obj: vec![NONE; src.n_objects()],
            arr: vec![NONE; src.n_arrows()],
            owner_obj: vec![NONE; dst.n_objects()],
            owner_arr: vec![NONE; dst.n_arrows()],
            placed: Vec::new(),
            trail: Vec::new(),
            work: Vec::new(),
            req_obj: vec![NONE; src.n_objects()],
            req_arr: vec![NONE; src.n_arrows()],
        }
    }

    fn undo(&mut self, mark: usize) {
        while self.trail.len() > mark {
            match self.trail.pop().expect("len > mark") {
                Trail::Obj(x) => {
                    let y = self.obj[x as usize];
                    if self.owner_obj[y as usize] == x {
                        self.owner_obj[y as usize] = NONE;
                        self.relink(y);
                    }
                    self.obj[x as usize] = NONE;
                    self.placed.pop();
                }
                Trail::Arr(a) => {
                    let b = self.arr[a as usize];
                    if self.owner_arr[b as usize] == a {
                        self.owner_arr[b as usize] = NONE;
                    }
                    self.arr[a as usize] = NONE;
                }
            }
        }
        self.work.clear();
    }

    /// Removes `y` from the free list of its class (bijective on objects only).
    fn unlink(&mut self, y: u32) {
        if self.next_free.is_empty() {
            return;
        }
        let (p, n) = (self.prev_free[y as usize], self.next_free[y as usize]);
        self.next_free[p as usize] = n;
        self.prev_free[n as usize] = p;
    }

    /// Puts `y` back where [`State::unlink`] took it from (undone in reverse order).
    fn relink(&mut self, y: u32) {
        if self.next_free.is_empty() {
            return;
        }
        let (p, n) = (self.prev_free[y as usize], self.next_free[y as usize]);
        self.next_free[p as usize] = y;
        self.prev_free[n as usize] = y;
    }

    /// The candidates of an object step, before any is tried.
    fn object_cands(&self, x: u32) -> Cands {
        if self.req_obj[x as usize] != NONE {
            return Cands::List(vec![self.req_obj[x as usize]], 0);
        }
        let k = self.src_class[x as usize];
        if k == NONE {
            return Cands::List(Vec::new(), 0);
        }
        if self.next_free.is_empty() {
            Cands::Scan { class: k, pos: 0 }
        } else {
            Cands::Free {
                cur: (self.dst.n_objects() + k as usize) as u32,
            }
        }
    }

    /// The next candidate of a frame, in the current state (`None`: no more, or the budget
    /// ran out while scanning, then `*stop` is set).
    fn next_cand(
        &self,
        step: Step,
        cands: &mut Cands,
        budget: &Budget,
        scanned: &mut u64,
        stop: &mut bool,
    ) -> Option<u32> {
        match cands {
            Cands::List(v, next) => {
                let c = v.get(*next).copied();
                *next += 1;
                c
            }
            Cands::Scan { class, pos } => {
                let Step::Obj(x) = step else { return None };
                let members = &self.classes[*class as usize];
                while *pos < members.len() {
                    let y = members[*pos];
                    *pos += 1;
                    *scanned += 1;
                    if budget.tick(*scanned) {
                        *stop = true;
                        return None;
                    }
                    if self.obj_ok(x, y) {
                        return Some(y);
                    }
                }
                None
            }
            Cands::Free { cur } => {
                let Step::Obj(x) = step else { return None };
                let n = self.dst.n_objects() as u32;
                loop {
                    let y = self.next_free[*cur as usize];
                    if y >= n {
                        return None;
                    }
                    *cur = y;
                    *scanned += 1;
                    if budget.tick(*scanned) {
                        *stop = true;
                        return None;
                    }
                    if self.obj_ok(x, y) {
                        return Some(y);
                    }
                }
            }
        }
    }

    fn obj_ok(&self, x: u32, y: u32) -> bool {
        let c = self.cons;
        if self.req_obj[x as usize] != NONE && self.req_obj[x as usize] != y {
            return false;
        }
        if let Some(p) = &c.section_of {
            if p.objects[y as usize].raw() != x {
                return false;
            }
        }
        if let Some(col) = &c.colours {
            if col.src_objects[x as usize] != col.dst_objects[y as usize] {
                return false;
            }
        }
        if (c.bijective_on_objects || c.isomorphism) && self.owner_obj[y as usize] != NONE {
            return false;
        }
        if self.src_class[x as usize] == NONE
            || self.dst_class[y as usize] != self.src_class[x as usize]
        {
            return false;
        }
        if let (Some(sh), Some(dh)) = (&self.shom, &self.dhom) {
            let cmp = |s: u32, d: u32| -> bool {
                if c.isomorphism {
                    s == d
                } else {
                    (!c.faithful || s <= d) && (!c.full || s >= d)
                }
            };
            if !cmp(sh.get(x, x), dh.get(y, y)) {
                return false;
            }
            if c.full && !c.isomorphism {
                // s >= d must hold where d > 0 too: compare with every placed object.
                for &x2 in &self.placed {
                    let y2 = self.obj[x2 as usize];
                    if !cmp(sh.get(x, x2), dh.get(y, y2)) || !cmp(sh.get(x2, x), dh.get(y2, y)) {
                        return false;
                    }
                }
                return true;
            }
            // Isomorphism or faithful: only the non-empty source hom-sets can fail, plus (for
            // an isomorphism, injective on placed objects) an owned neighbour of y whose
            // preimage is no neighbour of x, caught by counting.
            for (nbrs, out) in [(&sh.out[x as usize], true), (&sh.inc[x as usize], false)] {
                let mut placed_nbrs = 0usize;
                for &x2 in nbrs {
                    let y2 = self.obj[x2 as usize];
                    if y2 == NONE {
                        continue;
                    }
                    placed_nbrs += 1;
                    let (s, d) = if out {
                        (sh.get(x, x2), dh.get(y, y2))
                    } else {
                        (sh.get(x2, x), dh.get(y2, y))
                    };
                    if !cmp(s, d) {
                        return false;
                    }
                }
                if c.isomorphism {
                    let dn = if out {
                        &dh.out[y as usize]
                    } else {
                        &dh.inc[y as usize]
                    };
                    let owned = dn
                        .iter()
                        .filter(|&&y2| self.owner_obj[y2 as usize] != NONE)
                        .count();
                    if owned != placed_nbrs {
                        return false;
                    }
                }
            }
        }
        true
    }

    /// Places `F x = y` and propagates. Returns false on a clash.
    fn assign_obj(&mut self, x: u32, y: u32) -> bool {
        let cur = self.obj[x as usize];
        if cur != NONE {
            return cur == y;
        }
        if !self.obj_ok(x, y) {
            return false;
        }
        self.obj[x as usize] = y;
        if self.owner_obj[y as usize] == NONE {
            self.owner_obj[y as usize] = x;
            self.unlink(y);
        }
        self.placed.push(x);
        self.trail.push(Trail::Obj(x));
        let ix = self.src.identity(ObjId::from_u32(x)).raw();
        let iy = self.dst.identity(ObjId::from_u32(y)).raw();
        self.assign_arr(ix, iy) && self.propagate()
    }

    fn arr_ok(&self, a: u32, b: u32) -> bool {
        let (src, dst, c) = (self.src, self.dst, self.cons);
        let (aa, bb) = (ArrowId::from_u32(a), ArrowId::from_u32(b));
        let (fx, fy) = (self.obj[src.dom(aa).index()], self.obj[src.cod(aa).index()]);
        if dst.dom(bb).raw() != fx || dst.cod(bb).raw() != fy {
            return false;
        }
        if self.req_arr[a as usize] != NONE && self.req_arr[a as usize] != b {
            return false;
        }
        if !self.sprops[a as usize].admits(&self.dprops[b as usize]) {
            return false;
        }
        if let Some(p) = &c.section_of {
            if p.arrows[b as usize].raw() != a {
                return false;
            }
        }
        if let Some(col) = &c.colours {
            if col.src_arrows[a as usize] != col.dst_arrows[b as usize] {
                return false;
            }
        }
        if c.isomorphism && self.owner_arr[b as usize] != NONE {
            return false;
        }
        if c.faithful && !c.isomorphism {
            for p in src.hom(src.dom(aa), src.cod(aa)) {
                if p != aa && self.arr[p.index()] == b {
                    return false;
                }
            }
        }
        true
    }

    /// Sets `F a = b` (objects of `a` must be placed) and queues it for propagation.
    fn assign_arr(&mut self, a: u32, b: u32) -> bool {
        let cur = self.arr[a as usize];
        if cur != NONE {
            return cur == b;
        }
        if !self.arr_ok(a, b) {
            return false;
        }
        self.arr[a as usize] = b;
        if self.owner_arr[b as usize] == NONE {
            self.owner_arr[b as usize] = a;
        }
        self.trail.push(Trail::Arr(a));
        self.work.push(a);
        true
    }

    fn propagate(&mut self) -> bool {
        let (src, dst) = (self.src, self.dst);
        while let Some(a) = self.work.pop() {
            let aa = ArrowId::from_u32(a);
            let fa = ArrowId::from_u32(self.arr[a as usize]);
            for &b in src.outgoing(src.cod(aa)) {
                let fb = self.arr[b.index()];
                if fb == NONE {
                    continue;
                }
                let (Some(ba), Some(img)) =
                    (src.compose(b, aa), dst.compose(ArrowId::from_u32(fb), fa))
                else {
                    return false;
                };
                if !self.assign_arr(ba.raw(), img.raw()) {
                    return false;
                }
            }
            for &b in src.incoming(src.dom(aa)) {
                let fb = self.arr[b.index()];
                if fb == NONE {
                    continue;
                }
                let (Some(ab), Some(img)) =
                    (src.compose(aa, b), dst.compose(fa, ArrowId::from_u32(fb)))
                else {
                    return false;
                };
                if !self.assign_arr(ab.raw(), img.raw()) {
                    return false;
                }
            }
        }
        true
    }

    fn candidates(&self, step: Step) -> Cands {
        match step {
            Step::Obj(x) => self.object_cands(x),
            Step::Arr(a) => {
                let aa = ArrowId::from_u32(a);
                let fx = ObjId::from_u32(self.obj[self.src.dom(aa).index()]);
                let fy = ObjId::from_u32(self.obj[self.src.cod(aa).index()]);
                let v = self
                    .dst
                    .hom(fx, fy)
                    .map(|b| b.raw())
                    .filter(|&b| self.arr_ok(a, b))
                    .collect();
                Cands::List(v, 0)
            }
        }
    }

    fn assigned(&self, step: Step) -> bool {
        match step {
            Step::Obj(x) => self.obj[x as usize] != NONE,
            Step::Arr(a) => self.arr[a as usize] != NONE,
        }
    }

    fn leaf_ok(&self) -> bool {
        if self.arr.contains(&NONE) || self.obj.contains(&NONE) {
            return false;
        }
        if self.cons.full && !self.cons.isomorphism {
            let (src, dst) = (self.src, self.dst);
            let mut stamp = vec![u32::MAX; dst.n_arrows()];
            let mut tick = 0u32;
            for x in src.objects() {
                // group the outgoing arrows of x by codomain
                let mut by_cod: Vec<Vec<ArrowId>> = vec![Vec::new(); src.n_objects()];
                for &a in src.outgoing(x) {
                    by_cod[src.cod(a).index()].push(a);
                }
                for (y, arrows) in by_cod.iter().enumerate() {
                    tick = tick.wrapping_add(1);
                    let mut distinct = 0usize;
                    for &a in arrows {
                        let b = self.arr[a.index()] as usize;
                        if stamp[b] != tick {
                            stamp[b] = tick;
                            distinct += 1;
                        }
                    }
                    let (fx, fy) = (
                        ObjId::from_u32(self.obj[x.index()]),
                        ObjId::from_u32(self.obj[y]),
                    );
                    if distinct != dst.hom(fx, fy).count() {
                        return false;
                    }
                }
            }
        }
        true
    }

    fn functor(&self) -> Functor {
        Functor {
            objects: self.obj.iter().map(|&y| ObjId::from_u32(y)).collect(),
            arrows: self.arr.iter().map(|&b| ArrowId::from_u32(b)).collect(),
        }
    }
}

/// A set of non-identity arrows that, with the identities, generates every arrow of `c` under
/// composition; chosen greedily in the given order (arrows not listed come after, in id order).
fn generators(c: &FiniteCategory, order: &[ArrowId]) -> Vec<ArrowId> {
    let m = c.n_arrows();
    let mut inset = vec![false; m];
    let mut members: Vec<ArrowId> = Vec::new();
    let mut work = Vec::new();
    fn add(a: ArrowId, inset: &mut [bool], members: &mut Vec<ArrowId>, work: &mut Vec<ArrowId>) {
        if !inset[a.index()] {
            inset[a.index()] = true;
            members.push(a);
            work.push(a);
        }
    }
    let close = |inset: &mut Vec<bool>, members: &mut Vec<ArrowId>, work: &mut Vec<ArrowId>| {
        while let Some(e) = work.pop() {
            let ins: Vec<ArrowId> = c
                .incoming(c.dom(e))
                .iter()
                .copied()
                .filter(|x| inset[x.index()])
                .collect();
            for x in ins {
                if let Some(p) = c.compose(e, x) {
                    add(p, inset, members, work);
                }
            }
            let outs: Vec<ArrowId> = c
                .outgoing(c.cod(e))
                .iter()
                .copied()
                .filter(|x| inset[x.index()])
                .collect();
            for x in outs {
                if let Some(p) = c.compose(x, e) {
                    add(p, inset, members, work);
                }
            }
        }
    };
    for x in c.objects() {
        add(c.identity(x), &mut inset, &mut members, &mut work);
    }
    close(&mut inset, &mut members, &mut work);
    let mut gens = Vec::new();
    for a in order.iter().copied().chain(c.arrows()) {
        if a.index() < m && !inset[a.index()] {
            gens.push(a);
            add(a, &mut inset, &mut members, &mut work);
            close(&mut inset, &mut members, &mut work);
        }
    }
    gens
}

fn steps(src: &FiniteCategory, cons: &Constraints) -> Vec<Step> {
    let n = src.n_objects();
    // Preferred order: in a coloured search, arrows of small colour classes first.
    let mut order: Vec<ArrowId> = src.arrows().collect();
    let mut obj_order: Vec<u32> = (0..n as u32).collect();
    if let Some(col) = &cons.colours {
        let mut size = hashbrown::HashMap::new();
        for &c in &col.src_arrows {
            *size.entry(c).or_insert(0usize) += 1;
        }
        order.sort_by_key(|a| (size[&col.src_arrows[a.index()]], a.index()));
        let mut osize = hashbrown::HashMap::new();
        for &c in &col.src_objects {
            *osize.entry(c).or_insert(0usize) += 1;
        }
        obj_order.sort_by_key(|&x| (osize[&col.src_objects[x as usize]], x));
    }
    let gens = generators(src, &order);
    // generators incident to each object, in generator order
    let mut incident: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, &g) in gens.iter().enumerate() {
        incident[src.dom(g).index()].push(i);
        if src.cod(g) != src.dom(g) {
            incident[src.cod(g).index()].push(i);
        }
    }
    let mut placed = vec![false; n];
    let mut used = vec![false; gens.len()];
    let mut out = Vec::new();
    let mut queue = std::collections::VecDeque::new();
    let mut queued = vec![false; n];
    let mut next_root = 0usize;
    loop {
        // breadth-first along the generators; a new root (in preferred order) when stuck
        let x = match queue.pop_front() {
            Some(x) => x,
            None => {
                while next_root < n && queued[obj_order[next_root] as usize] {
                    next_root += 1;
                }
                if next_root == n {
                    break;
                }
                let r = obj_order[next_root] as usize;
                queued[r] = true;
                r
            }
        };
        placed[x] = true;
        out.push(Step::Obj(x as u32));
        for &i in &incident[x] {
            let g = gens[i];
            let (d, c) = (src.dom(g).index(), src.cod(g).index());
            if !used[i] && placed[d] && placed[c] {
                used[i] = true;
                out.push(Step::Arr(g.raw()));
            }
            for y in [d, c] {
                if !queued[y] {
                    queued[y] = true;
                    queue.push_back(y);
                }
            }
        }
    }
    out
}

/// Searches the functors `src → dst` satisfying `cons`, calling `visit` on each (stop by
/// returning `false`); each is re-checked by the kernel first. See the module documentation.
pub fn search(
    src: &Category,
    dst: &Category,
    cons: &Constraints,
    budget: &Budget,
    mut visit: impl FnMut(&Functor) -> bool,
) -> Result<SearchStats, SearchError> {
    if let Some(p) = &cons.section_of {
        if let Some(v) = check_functor(dst, src, p, 1).into_iter().next() {
            return Err(SearchError::SectionNotAFunctor {
                reason: v.describe(dst, src, p),
            });
        }
    }
    let mut rejected = None;
    let mut stopped = false;
    let mut stats = search_unchecked(src, dst, cons, budget, |f| {
        let vs = match check_functor_until(src, dst, f, 1, &|| budget.expired()) {
            Ok(vs) => vs,
            Err(_) => {
                // The clock ran out in the re-check: this functor is not counted.
                stopped = true;
                return false;
            }
        };
        if let Some(v) = vs.into_iter().next() {
            rejected = Some(SearchError::rejected(
                "a functor found",
                v.describe(src, dst, f),
            ));
            return false;
        }
        visit(f)
    });
    if stopped {
        stats.found = stats.found.saturating_sub(1);
        stats.completion = Completion::OutOfBudget;
    }
    match rejected {
        Some(e) => Err(e),
        None => Ok(stats),
    }
}

/// The first functor satisfying `cons`, if any (re-checked by the kernel), with the
/// statistics.
pub fn first(
    src: &Category,
    dst: &Category,
    cons: &Constraints,
    budget: &Budget,
) -> Result<(Option<Functor>, SearchStats), SearchError> {
    let mut out = None;
    let stats = search(src, dst, cons, budget, |f| {
        out = Some(f.clone());
        false
    })?;
    Ok((out, stats))
}

/// The search engine itself, on tables the caller knows to be categories, without the
/// re-check of each leaf (the callers re-check what they return: an isomorphism as a whole, the
/// functors of a functor category).
pub(crate) fn search_unchecked(
    src: &FiniteCategory,
    dst: &FiniteCategory,
    cons: &Constraints,
    budget: &Budget,
    mut visit: impl FnMut(&Functor) -> bool,
) -> SearchStats {
    let mut stats = SearchStats {
        nodes: 0,
        found: 0,
        completion: Completion::Complete,
    };
    if cons.isomorphism && (src.n_objects() != dst.n_objects() || src.n_arrows() != dst.n_arrows())
    {
        return stats;
    }
    if cons.bijective_on_objects && src.n_objects() != dst.n_objects() {
        return stats;
    }
    if let Some(p) = &cons.section_of {
        if p.objects.len() != dst.n_objects() || p.arrows.len() != dst.n_arrows() {
            return stats;
        }
        if p.objects.iter().any(|x| x.index() >= src.n_objects())
            || p.arrows.iter().any(|a| a.index() >= src.n_arrows())
        {
            return stats;
        }
    }
    if let Some(col) = &cons.colours {
        if col.src_objects.len() != src.n_objects()
            || col.src_arrows.len() != src.n_arrows()
            || col.dst_objects.len() != dst.n_objects()
            || col.dst_arrows.len() != dst.n_arrows()
        {
            return stats;
        }
    }
    if src.n_objects() > 0 && dst.n_objects() == 0 {
        return stats;
    }
    let mut st = State::new(src, dst, cons);
    // Fixed images: recorded as requirements, then placed.
    for &(x, y) in &cons.fix_objects {
        if x.index() >= src.n_objects() || y.index() >= dst.n_objects() {
            return stats;
        }
        if st.req_obj[x.index()] != NONE && st.req_obj[x.index()] != y.raw() {
            return stats;
        }
        st.req_obj[x.index()] = y.raw();
    }
    for &(a, b) in &cons.fix_arrows {
        if a.index() >= src.n_arrows() || b.index() >= dst.n_arrows() {
            return stats;
        }
        if st.req_arr[a.index()] != NONE && st.req_arr[a.index()] != b.raw() {
            return stats;
        }
        for (x, y) in [(src.dom(a), dst.dom(b)), (src.cod(a), dst.cod(b))] {
            if st.req_obj[x.index()] != NONE && st.req_obj[x.index()] != y.raw() {
                return stats;
            }
            st.req_obj[x.index()] = y.raw();
        }
        st.req_arr[a.index()] = b.raw();
    }
    for x in 0..src.n_objects() {
        let y = st.req_obj[x];
        if y != NONE && !st.assign_obj(x as u32, y) {
            return stats;
        }
    }
    for &(a, b) in &cons.fix_arrows {
        if !(st.assign_arr(a.raw(), b.raw()) && st.propagate()) {
            return stats;
        }
    }
    let plan = steps(src, cons);
    let mut frames: Vec<Frame> = Vec::new();
    let mut descend = true;
    let mut scanned = 0u64;
    loop {
        if descend {
            let i = frames.len();
            if i == plan.len() {
                if st.leaf_ok() {
                    stats.found += 1;
                    if !visit(&st.functor()) {
                        return stats;
                    }
                }
                descend = false;
                continue;
            }
            let step = plan[i];
            let mark = st.trail.len();
            if st.assigned(step) {
                frames.push(Frame {
                    step: i,
                    cands: Cands::List(Vec::new(), 0),
                    mark,
                });
                continue;
            }
            let cands = st.candidates(step);
            frames.push(Frame {
                step: i,
                cands,
                mark,
            });
            descend = false;
        }
        // Try the next candidate of the top frame.
        let Some(top) = frames.last_mut() else {
            return stats;
        };
        st.undo(top.mark);
        let mut stop = false;
        let step = top.step;
        let cand = st.next_cand(plan[step], &mut top.cands, budget, &mut scanned, &mut stop);
        if stop {
            stats.completion = Completion::OutOfBudget;
            return stats;
        }
        let Some(cand) = cand else {
            frames.pop();
            continue;
        };
        stats.nodes += 1;
        if budget.exhausted(stats.nodes) {
            stats.completion = Completion::OutOfBudget;
            return stats;
        }
        let ok = match plan[step] {
            Step::Obj(x) => st.assign_obj(x, cand),
            Step::Arr(a) => st.assign_arr(a, cand) && st.propagate(),
        };
        if ok {
            descend = true;
        }
    }
}

/// [`first`] without the re-check (see [`search_unchecked`]).
pub(crate) fn first_unchecked(
    src: &FiniteCategory,
    dst: &FiniteCategory,
    cons: &Constraints,
    budget: &Budget,
) -> (Option<Functor>, SearchStats) {
    let mut out = None;
    let stats = search_unchecked(src, dst, cons, budget, |f| {
        out = Some(f.clone());
        false
    });
    (out, stats)
}
