import pytest
import torch

from habi_zoo.nn.batch_invariance import MIN_ROWS, pad_rows, padded_batch, rowwise_linear


def test_padding_appends_zero_rows_only_to_small_batches() -> None:
    x = torch.ones(2, 3)
    padded = pad_rows(x)
    assert padded.shape == (MIN_ROWS, 3) and torch.equal(padded[:2], x) and not padded[2:].any()
    tall = torch.ones(MIN_ROWS + 1, 3)
    assert pad_rows(tall) is tall
    assert padded_batch(1, rows_per_item=50) == 1
    assert padded_batch(1, rows_per_item=1) == MIN_ROWS
    assert padded_batch(1, rows_per_item=3) == 2
    assert padded_batch(9, rows_per_item=1) == 9


@pytest.mark.parametrize(("inputs", "outputs"), [(2, 256), (17, 256), (256, 256), (256, 6), (256, 1)])
def test_a_rows_result_is_the_same_in_every_batch(inputs: int, outputs: int) -> None:
    """The decision kernels' layer shapes, in the batches of 1 to 10 states x 1 or 50 candidates."""
    gen = torch.Generator().manual_seed(inputs * 1000 + outputs)
    weight, bias = torch.randn(outputs, inputs, generator=gen), torch.randn(outputs, generator=gen)
    row = torch.randn(1, inputs, generator=gen)
    reference = rowwise_linear(row, weight, bias)[0]
    for batch in [*range(1, 11), 50, 100, 150, 250, 500]:
        x = torch.randn(batch, inputs, generator=gen)
        position = int(torch.randint(0, batch, (), generator=gen))
        x[position] = row[0]
        assert torch.equal(rowwise_linear(x, weight, bias)[position], reference), (batch, position)
    torch.testing.assert_close(reference, torch.nn.functional.linear(row, weight, bias)[0], rtol=1e-5, atol=1e-4)
