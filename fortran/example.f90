! Example and test of the Fortran interfaces: E_2, a Planck grid
! out(nwave, nlayers) (the C layout [nlayers][nwave]), status handling, a
! Guillot profile (its T_irr = 0 limit is analytic), the intensity of an
! isothermal column (I = B) and the resolved spectra of a synthetic phase
! curve. Exit status 0 when every check passes.
program example
  use, intrinsic :: iso_c_binding, only: c_int, c_int32_t, c_size_t, c_double
  use respect
  implicit none
  real(c_double) :: wn(3) = [1000.0d0, 2000.0d0, 3000.0d0]
  real(c_double) :: temp(2) = [500.0d0, 1500.0d0]
  real(c_double) :: b(3, 2), bad(2)
  integer(c_int) :: s
  integer :: failures = 0
  integer, parameter :: nl = 21, nw = 3, nph = 8
  real(c_double), parameter :: pi = 3.14159265358979323846d0
  real(c_double) :: p(nl), g(nl), t(nl), gparams(6), tau(nw, nl), bb(nw, nl), mu(2), inten(nw, 2)
  real(c_double) :: phase(nph), fl(2, nph), fe(2, nph), outp(2), res(2, 2), reserr(2, 2)
  integer(c_int32_t) :: ideep(nw)
  integer :: i, j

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

  ! Guillot profile; with T_irr = 0: T^4 = 3/4 T_int^4 (2/3 + tau), tau = kappa' p 1e6 / g
  do i = 1, nl
    p(i) = 10.0d0**(-6.0d0 + 8.0d0 * (i - 1) / (nl - 1))
    g(i) = 2000.0d0
  end do
  gparams = [-3.0d0, -0.8d0, -0.8d0, 0.5d0, 0.0d0, 500.0d0]
  s = respect_tp_guillot(p, int(nl, c_size_t), gparams, g, t)
  call check(s == RESPECT_OK, 'guillot status')
  call check(all(abs(t / (0.75d0 * 500.0d0**4 * (2.0d0 / 3.0d0 + 1d-3 * p * 1d6 / g))**0.25d0 - 1) &
      < 1d-13), 'guillot T_irr = 0 limit')
  print '(a, f10.3, a, f10.3, a)', 'Guillot: T(top) = ', t(1), ' K, T(bottom) = ', t(nl), ' K'

  ! intensity of an isothermal column: I(mu) = B(T) with the LINEAR scheme
  do i = 1, nl
    tau(:, i) = 0.5d0 * (i - 1) * [1.0d0, 2.0d0, 3.0d0]
    bb(:, i) = [(respect_planck_wn(wn(j), 1300.0d0), j = 1, nw)]
  end do
  ideep = nl - 1
  mu = [1.0d0, 0.5d0]
  s = respect_intensity(tau, bb, int(nl, c_size_t), int(nw, c_size_t), ideep, 0_c_size_t, mu, &
      2_c_size_t, RESPECT_RT_LINEAR, inten)
  call check(s == RESPECT_OK, 'intensity status')
  call check(all(abs(inten(:, 1) / bb(:, 1) - 1) < 1d-12) .and. all(abs(inten(:, 2) / bb(:, 1) - 1) &
      < 1d-12), 'isothermal intensity I = B')
  s = respect_intensity(tau, bb, int(nl, c_size_t), int(nw, c_size_t), ideep, 0_c_size_t, mu, &
      2_c_size_t, 7_c_int32_t, inten)
  call check(s == RESPECT_ERR_BAD_OPTION, 'bad scheme reported')

  ! resolved spectra of F = 1 + 0.3 cos(xi) (and 2 + 0.1 cos(xi)): J(0) = F0 + C1 / T_1, T_1 = pi/4
  do i = 1, nph
    phase(i) = (i - 1) / real(nph, c_double) + 0.03d0
    fl(:, i) = [1.0d0, 2.0d0] + [0.3d0, 0.1d0] * cos(2 * pi * (phase(i) - 0.5d0))
    fe(:, i) = 0.01d0
  end do
  outp = [0.5d0, 0.0d0]
  s = respect_resolve_spectra(phase, int(nph, c_size_t), fl, fe, 2_c_size_t, 1_c_size_t, outp, &
      2_c_size_t, res, reserr)
  call check(s == RESPECT_OK, 'resolve_spectra status')
  call check(abs(res(1, 1) - (1.0d0 + 0.3d0 / (pi / 4))) < 1d-12 .and. &
      abs(res(2, 1) - (2.0d0 + 0.1d0 / (pi / 4))) < 1d-12, 'resolved dayside')
  call check(abs(res(1, 2) - (1.0d0 - 0.3d0 / (pi / 4))) < 1d-12, 'resolved nightside')
  call check(all(reserr > 0), 'resolved errors positive')
  print '(a, 2es16.8, a, 2es12.4)', 'resolved dayside spectrum: ', res(:, 1), ' +- ', reserr(:, 1)
  s = respect_resolve_spectra(phase, int(nph, c_size_t), fl, fe, 2_c_size_t, 5_c_size_t, outp, &
      2_c_size_t, res, reserr)
  call check(s /= RESPECT_OK, 'order 5 rejected')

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
