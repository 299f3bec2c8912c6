! Example and test of the Fortran interfaces: E_2, a Planck grid
! out(nwave, nlayers) (the C layout [nlayers][nwave]), and status handling.
! Exit status 0 when every check passes.
program example
  use, intrinsic :: iso_c_binding, only: c_int, c_size_t, c_double
  use respect
  implicit none
  real(c_double) :: wn(3) = [1000.0d0, 2000.0d0, 3000.0d0]
  real(c_double) :: temp(2) = [500.0d0, 1500.0d0]
  real(c_double) :: b(3, 2), bad(2)
  integer(c_int) :: s
  integer :: failures = 0

  print '(a, es24.16)', 'E_2(1) = ', respect_expn(2, 1.0d0)
  call check(abs(respect_expn(2, 1.0d0) - 0.14849550677592204792d0) < 1d-15, 'E_2(1)')

  s = respect_planck_wn_2d(wn, 3_c_size_t, temp, 2_c_size_t, b)
  call check(s == RESPECT_OK, 'planck status')
  call check(b(3, 2) == respect_planck_wn(3000.0d0, 1500.0d0), 'planck layout out(nwave, nlayers)')
  print '(a, es24.16)', 'B(3000 cm-1, 1500 K) = ', b(3, 2)

  b = -1.0d0
  bad = [500.0d0, -1.0d0]
  s = respect_planck_wn_2d(wn, 3_c_size_t, bad, 2_c_size_t, b)
  call check(s == RESPECT_ERR_DOMAIN, 'planck domain status')
  call check(all(b == -1.0d0), 'output untouched on error')
  call check(respect_message(s) == 'an input is outside the domain of the kernel', 'message')
  print '(a, i0, 2a)', 'status ', s, ': ', respect_message(s)

  if (failures /= 0) then
    print '(i0, a)', failures, ' Fortran checks failed'
    error stop 1
  end if
  print '(a)', 'fortran example: all checks passed'

contains

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      failures = failures + 1
      print '(2a)', 'FAILED: ', what
    end if
  end subroutine check

end program example
