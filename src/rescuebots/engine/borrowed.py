"""Borrowed views of the mission state, so that calling a phase costs no reference counting.

A numba ``structref`` is reference-counted: every compiled function it is passed to increments
and decrements its count, and every array read from it, with atomic instructions that numba's
pruning removes only in the simplest functions. Measured on this engine, the phases spent 84% of
their time in those atomics and ran 3.5 times slower than the single-function kernel.

``borrow(s)`` gives a :class:`Borrowed` handle to the record ``s``: a plain pointer to its fields,
with no count. Reading an array field gives a view without an owner (no count either); reading a
field that is itself a record gives its handle; scalars read and write as usual, and an array
written to a field is owned by the record (counted as a structref does it). A handle is valid
while its record lives: :func:`rescuebots.engine.mission.advance` borrows the mission it was
given, for the length of the call, and hands the handles to the phases. Nothing borrowed is
stored or returned.
"""

from __future__ import annotations

from numba.core import cgutils, types
from numba.core.typing.templates import AttributeTemplate
from numba.experimental.structref import _Utils
from numba.extending import (
    infer_getattr,
    intrinsic,
    lower_getattr_generic,
    lower_setattr_generic,
    models,
    overload,
    register_model,
)


class Borrowed(types.Type):
    """The numba type of a handle to a record of type ``struct_type`` (a ``types.StructRef``)."""

    def __init__(self, struct_type: types.StructRef) -> None:
        self.struct_type = struct_type
        super().__init__(name=f"Borrowed[{struct_type}]")


register_model(Borrowed)(models.OpaqueModel)  # a pointer to the record's fields: nothing to count


def _field_type(ft):
    return Borrowed(ft) if isinstance(ft, types.StructRef) else ft


@infer_getattr
class _BorrowedAttributes(AttributeTemplate):
    key = Borrowed

    def generic_resolve(self, typ, attr):
        fields = typ.struct_type.field_dict
        return _field_type(fields[attr]) if attr in fields else None


def _fields(context, builder, typ, ptr):
    valtype = typ.struct_type.get_data_type()
    alloc = context.data_model_manager[valtype].get_value_type()
    return cgutils.create_struct_proxy(valtype)(context, builder, ref=builder.bitcast(ptr, alloc.as_pointer()))


@lower_getattr_generic(Borrowed)
def _get(context, builder, typ, ptr, attr):
    ft = typ.struct_type.field_dict[attr]
    value = getattr(_fields(context, builder, typ, ptr), attr)
    if isinstance(ft, types.StructRef):
        return builder.bitcast(_Utils(context, builder, ft).get_data_pointer(value), cgutils.voidptr_t)
    if isinstance(ft, types.Array):
        ary = context.make_array(ft)(context, builder, value=value)
        view = context.make_array(ft)(context, builder)
        context.populate_array(view, data=ary.data, shape=ary.shape, strides=ary.strides, itemsize=ary.itemsize, meminfo=None)
        return view._getvalue()
    return value


@lower_setattr_generic(Borrowed)
def _set(context, builder, sig, args, attr):
    typ, valty = sig.args
    ft = typ.struct_type.field_dict[attr]
    fields = _fields(context, builder, typ, args[0])
    value = context.cast(builder, args[1], valty, ft)
    old = getattr(fields, attr)
    context.nrt.incref(builder, ft, value)
    context.nrt.decref(builder, ft, old)
    setattr(fields, attr, value)


@intrinsic
def _borrow(typingctx, record):  # noqa: ANN001, ANN202
    if not isinstance(record, types.StructRef):
        return None

    def codegen(context, builder, sig, args):  # noqa: ANN001, ANN202
        return builder.bitcast(_Utils(context, builder, sig.args[0]).get_data_pointer(args[0]), cgutils.voidptr_t)

    return Borrowed(record)(record), codegen


def borrow(record):  # noqa: ANN001, ANN201
    """A :class:`Borrowed` handle to ``record`` (a structref), valid while ``record`` lives.

    In plain Python (``NUMBA_DISABLE_JIT=1``, the determinism checker's reference run) the records
    are plain objects and this returns ``record`` itself.
    """
    return record


@overload(borrow)
def _borrow_compiled(record):  # noqa: ANN001, ANN202
    if isinstance(record, types.StructRef):
        return lambda record: _borrow(record)
    return None
